// Light picking and light densities. Lights are the emissive triangles, picked uniformly by
// area for now: the density of a light point is LightInfo.inv_area per unit area.
#ifndef TIDE_SHARED_LIGHTS_H
#define TIDE_SHARED_LIGHTS_H
#include "scene_types.h"

// Index k of the first cdf entry greater than u: a branch-free binary search whose trip count,
// TIDE_LIGHT_POW2 (a power of two >= count, set by the host from the scene), is a compile-time
// constant, so the loop unrolls and the work-item loop around it still vectorizes.
#ifndef TIDE_LIGHT_POW2
#define TIDE_LIGHT_POW2 1u
#endif
TIDE_FN uint light_pick(TIDE_GLOBAL const float* cdf, uint count, float u) {
    uint k = 0;
#ifdef __OPENCL_C_VERSION__
#pragma unroll
#endif
    for (uint step = TIDE_LIGHT_POW2; step > 0; step >>= 1) {
        if (k + step <= count && cdf[k + step - 1] <= u) k += step;
    }
    return k < count ? k : count - 1;
}

// Solid-angle density of reaching a light point at distance `dist2` squared, seen at cosine
// `cos_light` from its normal.
TIDE_FN float light_pdf_solid_angle(LightInfo info, float dist2, float cos_light) {
    return cos_light > 0.0f ? dist2 * info.inv_area / cos_light : 0.0f;
}
#endif
