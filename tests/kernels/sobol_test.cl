// Test kernel for the Sobol sampler: the values the path kernels draw through sample_rand4
// (built with -DTIDE_SOBOL by tests/sobol_test.cpp), as bits and as floats, for n keys.
#include "shared/sampler.h"

// Key i: pixel (i * 7919) % 4099, sample i % 1031, bounce i % 5, group i % 3.
__kernel void sobol_values(uint seed, uint n, __global uint* restrict bits,
                           __global float* restrict u) {
    uint i = get_global_id(0);
    if (i >= n) return;
    uint pixel = (i * 7919u) % 4099u, sample = i % 1031u, bounce = i % 5u, group = i % 3u;
    Uint4 b = sobol_bits4(seed, pixel, sample, bounce, group);
    Rand4 r = sample_rand4(seed, pixel, sample, bounce, group);
    bits[4 * i] = b.x;
    bits[4 * i + 1] = b.y;
    bits[4 * i + 2] = b.z;
    bits[4 * i + 3] = b.w;
    u[4 * i] = r.a;
    u[4 * i + 1] = r.b;
    u[4 * i + 2] = r.c;
    u[4 * i + 3] = r.d;
}
