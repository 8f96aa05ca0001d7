// accumulate: adds one finished megakernel wave into the film. Work-item i owns one pixel and adds
// that pixel's slots i, i + npix, ... in order, so no two work-items touch one pixel and no atomics
// are needed; each sample goes in through film_add (shared/film_add.h: exact fixed-point sums,
// NaN/Inf and clamp counts), so the image does not depend on --paths.
// With TIDE_AOV (Mitsuba's aov integrator, shared/aov.h) it adds the first hits' values too,
// into aov_film (TIDE_AOV_CHANNELS sums per pixel), with aov_ids (per primitive its shape and
// primitive index).
// Inputs: rad, flags, clamped of slots [0, n). Outputs: film, counters (and aov_film).
#include "shared/aov.h"
#include "shared/film_add.h"
#include "shared/kernel_args.h"
#include "shared/path_state.h"
#include "shared/scene_types.h"

__kernel void accumulate(TIDE_PS_PARAMS uint n, ulong wave_begin,
                         uint npix TIDE_KA_PARAMS(TIDE_KA_ACCUMULATE)) {
    uint i = get_global_id(0);
    if (i >= n || i >= npix) return;
    uint pixel = (uint)((wave_begin + i) % npix);
    FilmPixel fp = film[pixel];
    FilmDrops drops = {0u, 0u, 0u};
#ifdef TIDE_AOV
    long aov[TIDE_AOV_CHANNELS];
    for (uint c = 0u; c < TIDE_AOV_CHANNELS; ++c) aov[c] = aov_film[pixel * TIDE_AOV_CHANNELS + c];
#endif
    for (uint s = i; s < n; s += npix) {
        film_add(TIDE_PS_ARGS s, &fp, &drops);
#ifdef TIDE_AOV
        aov_add(TIDE_PS_ARGS s, aov_ids, aov);
#endif
    }
    film[pixel] = fp;
#ifdef TIDE_AOV
    for (uint c = 0u; c < TIDE_AOV_CHANNELS; ++c) aov_film[pixel * TIDE_AOV_CHANNELS + c] = aov[c];
#endif
    film_drops(drops, counters);
}
