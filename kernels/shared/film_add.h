// film_add: one finished sample into its pixel's exact sums, the body of the accumulate stage
// (kernels/accumulate.cl, after a megakernel wave) and of the wavefront's regenerate stage
// (kernels/regenerate.cl). The sums are fixed-point integers (scene_types.h, FilmPixel), so the
// image does not depend on the order samples arrive in. NaN/Inf samples are zeroed and counted
// in `drops`; so are the samples a shade kernel ended at a NaN (flag TIDE_PATH_NAN) and, with
// TIDE_CLAMP, those the firefly clamp cut. OpenCL only: the path state is kernel parameters.
#ifndef TIDE_SHARED_FILM_ADD_H
#define TIDE_SHARED_FILM_ADD_H
#include "path_state.h"
#include "scene_types.h"

#ifdef __OPENCL_C_VERSION__
// Per-work-item drop counts, added to the render's Counters with one atomic each (film_drops).
typedef struct {
    uint nan_accumulate, nan_shade, clamped;
} FilmDrops;

// Fixed-point value of one sample (already finite, >= 0 and clamped).
TIDE_FN long fixed_sum(real v) {
    return convert_long_rte(v * TIDE_FILM_SUM_SCALE);
}
TIDE_FN long fixed_sq(real v) {
    return convert_long_rte(v * v * TIDE_FILM_SQ_SCALE);
}
TIDE_FN real film_value(real v) {
    return clamp(v, RL(0.0), TIDE_FILM_MAX_VALUE);
}

// Adds the sample of slot s to *fp.
TIDE_FN void film_add(TIDE_PS_PARAMS uint s, FilmPixel* fp, FilmDrops* d) {
    real r = ps_rad_r[s], g = ps_rad_g[s], b = ps_rad_b[s];
    if (!is_finite_bits(r) || !is_finite_bits(g) || !is_finite_bits(b)) {
        ++d->nan_accumulate;
        r = g = b = RL(0.0);
    }
    d->nan_shade += (ps_flags[s] & TIDE_PATH_NAN) != 0u;
#ifdef TIDE_MASK_SEEN
    // A path that only crossed masks and null surfaces adds nothing (shared/mask.h).
    if ((ps_flags[s] & TIDE_PATH_SEEN) == 0u) r = g = b = RL(0.0);
#endif
#ifdef TIDE_CLAMP
    d->clamped += ps_clamped[s] > RL(0.0);
#endif
    r = film_value(r);
    g = film_value(g);
    b = film_value(b);
    fp->sum_r = add_sat(fp->sum_r, fixed_sum(r));
    fp->sum_g = add_sat(fp->sum_g, fixed_sum(g));
    fp->sum_b = add_sat(fp->sum_b, fixed_sum(b));
    fp->sq_r = add_sat(fp->sq_r, fixed_sq(r));
    fp->sq_g = add_sat(fp->sq_g, fixed_sq(g));
    fp->sq_b = add_sat(fp->sq_b, fixed_sq(b));
#if TIDE_PS_HAS(CLAMP)
    fp->clamped = add_sat(fp->clamped, fixed_sum(film_value(ps_clamped[s])));
#endif
    fp->count += 1;
}

// The work-item's drop counts into the render's counters, one atomic per non-zero count.
TIDE_FN void film_drops(FilmDrops d, __global Counters* counters) {
    if (d.nan_accumulate) atomic_add(&counters->nan_accumulate, d.nan_accumulate);
    if (d.nan_shade) atomic_add(&counters->nan_shade, d.nan_shade);
    if (d.clamped) atomic_add(&counters->clamped, d.clamped);
}
#endif
#endif
