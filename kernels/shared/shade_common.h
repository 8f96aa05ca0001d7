// Includes and helpers of the shade stage (shade_surface.inc).
#ifndef TIDE_SHARED_SHADE_COMMON_H
#define TIDE_SHARED_SHADE_COMMON_H
#include "brdf.h"
#include "bvh.h"  // TIDE_NO_HIT
#include "lights.h"
#include "material.h"
#include "path_state.h"
#include "rng.h"
#include "sampling.h"
#include "texture.h"

// Shading normal: the geometric normal turned towards the incoming ray (two-sided surfaces).
TIDE_FN Vec3 facing_normal(Vec3 n, Vec3 dir) {
    return v_scale(n, v_dot(n, dir) < 0.0f ? 1.0f : -1.0f);
}

// Shading normals (TIDE_SHADING_NORMALS), the rule: the interpolated normal ns is turned to the
// side of the geometric frame normal nf and used for the BRDF frame, unless the viewer (wo,
// world space) sees its back while seeing nf's front: then nf is used for this hit, so views
// below the shading horizon never turn black. Directions are then kept only when they leave on
// the side of the geometric surface that their shading-frame cosine claims (same_side), so no
// light leaks through the surface and no path continues into it.
TIDE_FN Vec3 shading_normal(Vec3 ns, Vec3 nf, Vec3 wo) {
    Vec3 o = v_scale(ns, v_dot(ns, nf) < 0.0f ? -1.0f : 1.0f);
    int agree = (v_dot(o, wo) > 0.0f) == (v_dot(nf, wo) > 0.0f);
    return v_select(agree, o, nf);
}
TIDE_FN int same_side(Vec3 w, Vec3 nf, float local_z) {
#ifdef TIDE_SHADING_NORMALS
    return (v_dot(w, nf) > 0.0f) == (local_z > 0.0f);
#else
    return 1;  // the frame normal is nf itself
#endif
}

// Textured kd and ks (TIDE_TEXTURES): the material's texture indices, -1 for none.
TIDE_FN void apply_textures(BrdfParams* m, TIDE_GLOBAL const float* materials, uint mat_count,
                            uint mi, TIDE_TEX_PARAMS, float u, float v) {
    int ta = (int)TIDE_SOA(materials, mat_count, TIDE_MAT_ALBEDO_TEX, mi);
    int ts = (int)TIDE_SOA(materials, mat_count, TIDE_MAT_SPEC_TEX, mi);
    if (ta >= 0) m->kd = tex_eval(TIDE_TEX_ARGS, (uint)ta, u, v);
    if (ts >= 0) m->ks = tex_eval(TIDE_TEX_ARGS, (uint)ts, u, v);
}
#endif
