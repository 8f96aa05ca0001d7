// The sampler of the path kernels: sample_rand4 gives the four uniforms of one dimension group
// (rng.h) of one (seed, pixel, sample index, bounce). Independent (rand4, the default) or, built
// with TIDE_SOBOL (--sampler sobol), Owen-scrambled Sobol (sobol.h). The Sobol code is compiled
// into the kernels only with TIDE_SOBOL, so the default kernels are unchanged; C++ sees both.
#ifndef TIDE_SHARED_SAMPLER_H
#define TIDE_SHARED_SAMPLER_H
#include "rng.h"
#if defined(TIDE_SOBOL) || !defined(__OPENCL_C_VERSION__)
#include "sobol.h"
#endif

TIDE_FN Rand4 sample_rand4(uint seed, uint pixel, uint sample, uint bounce, uint group) {
#ifdef TIDE_SOBOL
    return sobol_rand4(seed, pixel, sample, bounce, group);
#else
    return rand4(seed, pixel, sample, bounce, group);
#endif
}
#endif
