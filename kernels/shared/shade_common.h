// Includes and helpers of the shade stage (shade_surface.inc).
#ifndef TIDE_SHARED_SHADE_COMMON_H
#define TIDE_SHARED_SHADE_COMMON_H
#include "brdf.h"
#include "bvh.h"          // TIDE_NO_HIT
#include "kernel_args.h"  // TIDE_LIGHT_PARAMS, TIDE_LIGHT_ARGS
#include "light_bvh.h"
#include "lights.h"
#include "material.h"
#include "options.h"  // TIDE_ESTIMATOR_*
#include "path_state.h"
#include "perturb.h"
#include "sampler.h"
#include "sampling.h"
#include "texture.h"

// Shading normal: the geometric normal turned towards the incoming ray (two-sided surfaces).
TIDE_FN Vec3 facing_normal(Vec3 n, Vec3 dir) {
    return v_scale(n, v_dot(n, dir) < RL(0.0) ? RL(1.0) : -RL(1.0));
}

// Shading normals (TIDE_SHADING_NORMALS): two rules (docs/numerics.md, "Mesh normals").
// Mitsuba's (the default; Mitsuba 3's shading frame alone): the BRDF frame is the interpolated
// normal ns as it is, turned towards the viewer for two-sided models (as Mitsuba's twosided
// does) and kept for transmissive ones (wo.z < 0: inside); a one-sided model seen below it is
// black (the side test in shade_path.h); every direction the BRDF gives counts, also below the
// geometric surface, and its ray leaves on its own side of the geometric normal (as Mitsuba's
// spawn_ray). Tide's (TIDE_TIDE_NORMALS): ns is turned to the side of the geometric frame
// normal nf, unless the viewer (wo, world space) sees its back while seeing nf's front: then nf
// is used for this hit, so views below the shading horizon never turn black; directions are
// then kept only when they leave on the side of the geometric surface that their shading-frame
// cosine claims (same_side), so no light leaks through the surface and no path continues into
// it. Both give nf itself where ns is the geometric normal (no vertex normals).
TIDE_FN Vec3 shading_normal(Vec3 ns, Vec3 nf, Vec3 wo, int transmissive) {
#ifdef TIDE_TIDE_NORMALS
    (void)transmissive;
    Vec3 o = v_scale(ns, v_dot(ns, nf) < RL(0.0) ? -RL(1.0) : RL(1.0));
    int agree = (v_dot(o, wo) > RL(0.0)) == (v_dot(nf, wo) > RL(0.0));
    return v_select(agree, o, nf);
#else
    (void)nf;
    return v_select(transmissive, ns, facing_normal(ns, v_neg(wo)));
#endif
}
TIDE_FN int same_side(Vec3 w, Vec3 nf, real local_z) {
#if defined(TIDE_SHADING_NORMALS) && defined(TIDE_TIDE_NORMALS)
    return (v_dot(w, nf) > RL(0.0)) == (local_z > RL(0.0));
#else
    (void)w;
    (void)nf;
    (void)local_z;
    return 1;  // Mitsuba's rule, or the frame normal is nf itself
#endif
}
// Whether a direction w (local_z: its cosine in the BRDF frame) leaves below the geometric
// surface nf, so its ray starts on nf's back. With Mitsuba's rule w's own side of nf, else the
// frame's side (same_side held, or the frame normal is nf).
TIDE_FN int leaves_below(Vec3 w, Vec3 nf, real local_z) {
#if defined(TIDE_SHADING_NORMALS) && !defined(TIDE_TIDE_NORMALS)
    (void)local_z;
    return v_dot(w, nf) < RL(0.0);
#else
    (void)w;
    (void)nf;
    return local_z < RL(0.0);
#endif
}

// Estimators: TIDE_ESTIMATOR_MIS, _NEE, _BSDF (options.h).
#ifndef TIDE_ESTIMATOR
#define TIDE_ESTIMATOR TIDE_ESTIMATOR_MIS
#endif
// Weight of emission reached by BRDF sampling with density pdf_b, which next-event estimation
// reaches with density pdf_l; no_mis: at the camera or after a delta lobe.
TIDE_FN real bsdf_mis_weight(int no_mis, real pdf_b, real pdf_l) {
#if TIDE_ESTIMATOR == TIDE_ESTIMATOR_NEE
    return no_mis ? RL(1.0) : RL(0.0);
#elif TIDE_ESTIMATOR == TIDE_ESTIMATOR_BSDF
    return RL(1.0);
#else
    return no_mis ? RL(1.0) : power_heuristic(pdf_b, pdf_l);
#endif
}
// Weight of a next-event sample with density pdf_l that BRDF sampling reaches with pdf_b.
TIDE_FN real nee_mis_weight(int delta, real pdf_l, real pdf_b) {
#if TIDE_ESTIMATOR == TIDE_ESTIMATOR_MIS
    return delta ? RL(1.0) : power_heuristic(pdf_l, pdf_b);
#else
    return RL(1.0);
#endif
}

// With the light BVH (TIDE_PICK_BVH), the environment is picked against the tree with
// probability w_env / (w_env + importance of the root).
TIDE_FN real env_pick_share(TIDE_LIGHT_PARAMS, Vec3 x, Vec3 n) {
    if (lights.env_light == TIDE_NO_LIGHT) return RL(0.0);
    if (lights.lbvh_count == 0u) return RL(1.0);
    real w_env = light_weight(light_table, lights.count, lights.env_light, x, n);
    real w_tree = lbvh_importance(light_nodes, lights.lbvh_count, 0u, x, n) * TIDE_INV_PI;
    return w_env + w_tree > RL(0.0) ? w_env / (w_env + w_tree) : RL(0.0);
}

// A light picked at (x, n) with u: by potential contribution over all lights
// (TIDE_PICK_CONTRIBUTION, *sum gets the sum of weights), through the light BVH
// (TIDE_PICK_BVH; TIDE_NO_LIGHT where no light can contribute), or from the static
// distribution light_cdf. *prob gets the probability of the light picked, the value
// pick_probability() gives for it (computed here, so no second pass over the lights).
TIDE_FN uint pick_light(TIDE_LIGHT_PARAMS, Vec3 x, Vec3 n, real u, real* sum, real* prob) {
    (void)light_nodes;
    (void)light_trail;
    *sum = RL(0.0);
#if defined(TIDE_PICK_CONTRIBUTION)
    real weights[TIDE_MAX_CONTRIBUTION_LIGHTS];  // each light's, computed once
    *sum = light_weights(light_table, lights.count, x, n, weights);
    real w = RL(0.0);
    uint li = light_pick_weighted(weights, lights.count, *sum, u, &w);
    *prob = *sum > RL(0.0) ? w / *sum : RL(0.0);
    return li;
#elif defined(TIDE_PICK_BVH)
    real p_env = env_pick_share(TIDE_LIGHT_ARGS, x, n), p_tree = RL(0.0);
    *prob = p_env;
    if (u < p_env) return lights.env_light;
    uint li =
        lbvh_pick(light_nodes, lights.lbvh_count, x, n, (u - p_env) / (RL(1.0) - p_env), &p_tree);
    *prob = (RL(1.0) - p_env) * p_tree;
    return li;
#else
    uint li = light_pick(light_cdf, lights.count, u);
    *prob = TIDE_SOA(light_table, lights.count, TIDE_LIGHT_PICK, li);
    return li;
#endif
}

// Probability that pick_light at (x, n) chooses light li (sum: the weight sum it reported).
TIDE_FN real pick_probability(TIDE_LIGHT_PARAMS, uint li, Vec3 x, Vec3 n, real sum) {
    (void)light_cdf;
    (void)light_nodes;
    (void)light_trail;
    (void)x;
    (void)n;
    (void)sum;
#if defined(TIDE_PICK_CONTRIBUTION)
    return sum > RL(0.0) ? light_weight(light_table, lights.count, li, x, n) / sum : RL(0.0);
#elif defined(TIDE_PICK_BVH)
    real p_env = env_pick_share(TIDE_LIGHT_ARGS, x, n);
    if (li == lights.env_light) return p_env;
    return (RL(1.0) - p_env) *
           lbvh_pick_probability(light_nodes, lights.lbvh_count, light_trail[li], x, n);
#else
    return TIDE_SOA(light_table, lights.count, TIDE_LIGHT_PICK, li);
#endif
}

// Firefly clamp (--clamp M, built with TIDE_CLAMP=M): a contribution (throughput x emitted
// radiance x MIS weight, one per light found) longer than M as an RGB vector is scaled to
// length M; *removed gets the channel mean of what was cut, for the energy report. Emitters
// seen directly by the camera are not clamped.
TIDE_FN Vec3 clamp_contribution(Vec3 c, real* removed) {
#ifdef TIDE_CLAMP
    real len2 = v_length2(c);
    real scale = len2 > TIDE_CLAMP * TIDE_CLAMP ? TIDE_CLAMP * fast_rsqrt(len2) : RL(1.0);
    *removed = (RL(1.0) - scale) * (c.x + c.y + c.z) * (RL(1.0) / RL(3.0));
    return v_scale(c, scale);
#else
    *removed = RL(0.0);
    return c;
#endif
}

// A colour texture at the hit: texture id at (u, v), or with TIDE_MESH_ATTR, for Mitsuba's
// mesh_attribute, the hit's attribute times the texture's scale (its COLOR0).
#ifdef TIDE_MESH_ATTR
#define TIDE_ATTR_PARAM , Vec3 attr
#define TIDE_ATTR_ARG , attr
#else
#define TIDE_ATTR_PARAM
#define TIDE_ATTR_ARG
#endif
TIDE_FN Vec3 surface_tex(TIDE_TEX_PARAMS, uint id, real u, real v TIDE_ATTR_PARAM) {
    Vec3 c = tex_eval(TIDE_TEX_ARGS, id, u, v);
#ifdef TIDE_MESH_ATTR
    int is_attr = TIDE_SOA(tex_info, tex_count, TIDE_TEXI_KIND, id) == TIDE_TEX_ATTRIBUTE;
    c = v_select(is_attr, v_mul(attr, soa_vec3(tex_params, tex_count, TIDE_TEXF_COLOR0, id)), c);
#endif
    return c;
}

// Textured kd and ks (TIDE_TEXTURES, or mesh attributes with TIDE_MESH_ATTR), opacity
// (TIDE_MASK) and roughness (TIDE_ALPHA_TEX): the material's texture indices, -1 for none.
TIDE_FN void apply_textures(BrdfParams* m, TIDE_GLOBAL const float* materials, uint mat_count,
                            uint mi, TIDE_TEX_PARAMS, real u, real v TIDE_ATTR_PARAM) {
    int ta = (int)TIDE_SOA(materials, mat_count, TIDE_MAT_ALBEDO_TEX, mi);
    int ts = (int)TIDE_SOA(materials, mat_count, TIDE_MAT_SPEC_TEX, mi);
    if (ta >= 0) m->kd = surface_tex(TIDE_TEX_ARGS, (uint)ta, u, v TIDE_ATTR_ARG);
    if (ts >= 0) m->ks = surface_tex(TIDE_TEX_ARGS, (uint)ts, u, v TIDE_ATTR_ARG);
#ifdef TIDE_MASK
    int to = (int)TIDE_SOA(materials, mat_count, TIDE_MAT_MASK_TEX, mi);
    if (to >= 0) m->opacity = clamp01(tex_eval(TIDE_TEX_ARGS, (uint)to, u, v).x);
#endif
#ifdef TIDE_ALPHA_TEX  // textured roughness, kept off zero (a guard: the lobe's density)
    int tx = (int)TIDE_SOA(materials, mat_count, TIDE_MAT_ALPHA_TEX, mi);
    int ty = (int)TIDE_SOA(materials, mat_count, TIDE_MAT_ALPHA_TEX + 1u, mi);
    if (tx >= 0) m->ax = fmax(tex_eval(TIDE_TEX_ARGS, (uint)tx, u, v).x, RL(1e-4));
    if (ty >= 0) m->ay = fmax(tex_eval(TIDE_TEX_ARGS, (uint)ty, u, v).x, RL(1e-4));
#endif
}
#endif
