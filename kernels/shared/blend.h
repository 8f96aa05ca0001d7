// Mitsuba's blendbsdf, compiled in with TIDE_BLEND (docs/brdfs.md, "blendbsdf"). A blend is a
// material of the table that is never shaded: its components are other materials (blends
// again, or models), and at each hit extend replaces it by one of its components, the second
// with probability w (the weight, a constant or a grey texture at the hit's uv) and the first
// with 1 - w, down to a model. The path then shades, samples its light and scatters with that
// component alone: the expectation over the choice is the blend, f = (1 - w) f0 + w f1.
// The choice is made before the material sort (whose key is the material), from a uniform of
// its own dimension group (TIDE_RNG_BLEND), so the same seed gives the same bits whatever the
// pipeline; a nested blend reuses the uniform, rescaled to [0, 1) within the chosen interval.
// TIDE_BLEND is the deepest nesting in the scene (1: no blend inside a blend).
#ifndef TIDE_SHARED_BLEND_H
#define TIDE_SHARED_BLEND_H
#include "kernel_args.h"  // TIDE_KA_BLEND
#include "sampler.h"
#include "texture.h"

// A blend's table (TIDE_BLEND_TABLE_SIZE floats after the material rows, at the offset in its
// TIDE_MAT_BLEND field; the field is -1 for every other material).
#define TIDE_BLEND_WEIGHT 0u  // w, the probability of the second component
#define TIDE_BLEND_TEX 1u     // a grey texture replacing w (an index as a float), -1: none
#define TIDE_BLEND_FIRST 2u   // the first component's material (an index as a float)
#define TIDE_BLEND_SECOND 3u  // the second's
#define TIDE_BLEND_TABLE_SIZE 4u

#ifdef TIDE_BLEND
// What extend needs for the choice, after its other parameters (none without TIDE_BLEND):
// kernel_args.h's TIDE_KA_BLEND.
#define TIDE_BLEND_PARAMS TIDE_KA_BLEND(TIDE_KA_PARAM)
#define TIDE_BLEND_ARGS TIDE_KA_BLEND(TIDE_KA_NAME)

// The model material that a hit on material mi at texture coordinates (u, v) is shaded with:
// mi itself, or the component chosen at each level of its blends.
TIDE_FN uint blend_component(TIDE_GLOBAL const float* materials, uint mat_count, TIDE_TEX_PARAMS,
                             uint mi, real u, real v, uint seed, uint pixel, uint sample,
                             uint depth) {
    real x = sample_rand4(seed, pixel, sample, depth, TIDE_RNG_BLEND).a;
    for (uint level = 0u; level < TIDE_BLEND; ++level) {
        real at = TIDE_SOA(materials, mat_count, TIDE_MAT_BLEND, mi);
        if (at >= RL(0.0)) {
            uint o = (uint)at;
            real w = materials[o + TIDE_BLEND_WEIGHT];
#ifdef TIDE_TEXTURES
            real tex = materials[o + TIDE_BLEND_TEX];
            w = tex >= RL(0.0) ? tex_eval(TIDE_TEX_ARGS, (uint)tex, u, v).x : w;
#endif
            int second = x < w;  // never for w = 0, always for w = 1: no division by zero
            x = fmin(second ? x / w : (x - w) / (RL(1.0) - w), RL(0.99999994));  // below 1
            mi = (uint)materials[o + (second ? TIDE_BLEND_SECOND : TIDE_BLEND_FIRST)];
        }
    }
    return mi;
}
#else
#define TIDE_BLEND_PARAMS
#define TIDE_BLEND_ARGS
#endif
#endif
