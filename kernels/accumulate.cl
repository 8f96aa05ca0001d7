// accumulate: adds one finished wave into the film. Work-item i owns one pixel and adds that
// pixel's slots i, i + npix, ... in order, so no two work-items touch one pixel and no atomics
// are needed; the sums are exact fixed-point integers, so the image does not depend on --paths.
// NaN/Inf samples are zeroed and counted; so are the samples a shade kernel ended at a NaN
// (flag TIDE_PATH_NAN) and, with TIDE_CLAMP, those the firefly clamp cut: one atomic per
// work-item and counter, only when its count is not zero.
// With TIDE_AOV (Mitsuba's aov integrator, shared/aov.h) it adds the first hits' values too,
// into aov_film (TIDE_AOV_CHANNELS sums per pixel), with aov_ids (per primitive its shape and
// primitive index).
// Inputs: rad, flags, clamped of slots [0, n). Outputs: film, counters (and aov_film).
#include "shared/aov.h"
#include "shared/kernel_args.h"
#include "shared/path_state.h"
#include "shared/scene_types.h"

// Fixed-point value of one sample (already finite, >= 0 and clamped).
long fixed_sum(real v) {
    return convert_long_rte(v * TIDE_FILM_SUM_SCALE);
}
long fixed_sq(real v) {
    return convert_long_rte(v * v * TIDE_FILM_SQ_SCALE);
}
real film_value(real v) {
    return clamp(v, RL(0.0), TIDE_FILM_MAX_VALUE);
}

__kernel void accumulate(TIDE_PS_PARAMS uint n, ulong wave_begin,
                         uint npix TIDE_KA_PARAMS(TIDE_KA_ACCUMULATE)) {
    uint i = get_global_id(0);
    if (i >= n || i >= npix) return;
    uint pixel = (uint)((wave_begin + i) % npix);
    FilmPixel fp = film[pixel];
    uint nan_accumulate = 0u, nan_shade = 0u, clamped = 0u;
#ifdef TIDE_AOV
    long aov[TIDE_AOV_CHANNELS];
    for (uint c = 0u; c < TIDE_AOV_CHANNELS; ++c) aov[c] = aov_film[pixel * TIDE_AOV_CHANNELS + c];
#endif
    for (uint s = i; s < n; s += npix) {
        real r = ps_rad_r[s], g = ps_rad_g[s], b = ps_rad_b[s];
        if (!is_finite_bits(r) || !is_finite_bits(g) || !is_finite_bits(b)) {
            ++nan_accumulate;
            r = g = b = RL(0.0);
        }
        nan_shade += (ps_flags[s] & TIDE_PATH_NAN) != 0u;
#ifdef TIDE_MASK_SEEN
        // A path that only crossed masks and null surfaces adds nothing (shared/mask.h).
        if ((ps_flags[s] & TIDE_PATH_SEEN) == 0u) r = g = b = RL(0.0);
#endif
#ifdef TIDE_CLAMP
        clamped += ps_clamped[s] > RL(0.0);
#endif
        r = film_value(r);
        g = film_value(g);
        b = film_value(b);
        fp.sum_r = add_sat(fp.sum_r, fixed_sum(r));
        fp.sum_g = add_sat(fp.sum_g, fixed_sum(g));
        fp.sum_b = add_sat(fp.sum_b, fixed_sum(b));
        fp.sq_r = add_sat(fp.sq_r, fixed_sq(r));
        fp.sq_g = add_sat(fp.sq_g, fixed_sq(g));
        fp.sq_b = add_sat(fp.sq_b, fixed_sq(b));
#if TIDE_PS_HAS(CLAMP)
        fp.clamped = add_sat(fp.clamped, fixed_sum(film_value(ps_clamped[s])));
#endif
        fp.count += 1;
#ifdef TIDE_AOV
        aov_add(TIDE_PS_ARGS s, aov_ids, aov);
#endif
    }
    film[pixel] = fp;
#ifdef TIDE_AOV
    for (uint c = 0u; c < TIDE_AOV_CHANNELS; ++c) aov_film[pixel * TIDE_AOV_CHANNELS + c] = aov[c];
#endif
    if (nan_accumulate) atomic_add(&counters->nan_accumulate, nan_accumulate);
    if (nan_shade) atomic_add(&counters->nan_shade, nan_shade);
    if (clamped) atomic_add(&counters->clamped, clamped);
}
