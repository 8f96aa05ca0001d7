// Mitsuba's aov integrator (docs/numerics.md, "The aov integrator"): the values of each camera
// sample's first hit, summed per pixel beside the image (TIDE_AOV). shade records them at
// depth 0 (aov_record, into the AOV path-state group: 0 everywhere on a miss), accumulate adds
// them to the pixel's AOV sums (aov_add): TIDE_AOV_CHANNELS 64-bit sums per pixel after the
// film, the first TIDE_AOV_REAL_CHANNELS in fixed point (TIDE_FILM_SUM_SCALE, clamped to
// +-TIDE_FILM_MAX_VALUE), the others integers: the shape index, the primitive index and whether
// the ray hit anything. The host makes the EXR layers the scene asks for from these
// (host/render/image_io.cpp).
// Two layouts of the real channels: the fixed one below (every type of the first fifteen
// channels recorded, whatever the scene asks for), and with the types dp_du or dp_dv the
// packed one (TIDE_AOV_PACKED): the requested real types only, each from channel
// TIDE_AOV_AT_<TYPE> on (host/scene/scene.cpp, aov_first_channel), TIDE_AOV_USED channels in
// all, so that the AOV group and the sums keep their size. dp/du and dp/dv are extend's
// (extend_path.h: Mitsuba's, of the triangle's uvs or the sphere's parameterization), recorded
// there by aov_record_dp (aov_record.h).
#ifndef TIDE_SHARED_AOV_H
#define TIDE_SHARED_AOV_H
#include "brdf.h"
#include "bvh.h"         // TIDE_NO_HIT
#include "aov_record.h"  // the packed layout's aov_put
#include "path_state.h"
#include "scene_types.h"

// Channels of a pixel's AOV sums.
#define TIDE_AOV_DEPTH 0u     // distance along the camera ray from its origin (the near plane)
#define TIDE_AOV_POSITION 1u  // x, y, z
#define TIDE_AOV_GEO_NORMAL 4u
#define TIDE_AOV_SH_NORMAL 7u
#define TIDE_AOV_UV 10u
#define TIDE_AOV_ALBEDO 12u
#define TIDE_AOV_REAL_CHANNELS 15u
#define TIDE_AOV_SHAPE 15u  // Mitsuba's shape_index: 1, 2, ... per shape element, 0: miss
#define TIDE_AOV_PRIM 16u   // Mitsuba's prim_index: the triangle within its mesh, 0 otherwise
#define TIDE_AOV_HIT 17u    // 1 where the camera ray hit a surface
#define TIDE_AOV_CHANNELS 18u

#if defined(__OPENCL_C_VERSION__) && defined(TIDE_AOV)

// The albedo of a hit (Mitsuba's diffuse reflectance): the diffuse colour of the models with
// one (diffuse, plastic, rough plastic: on either side), else the BRDF towards the normal times
// pi, from the viewer's side (0 for the smooth models, and for a one-sided model seen from
// behind, `back`).
TIDE_FN Vec3 aov_albedo(BrdfParams m, Vec3 wo, int back) {
    int diffuse = m.type == TIDE_BRDF_LAMBERT || m.type == TIDE_BRDF_PLASTIC ||
                  m.type == TIDE_BRDF_ROUGH_PLASTIC;
    Vec3 f = v_scale(brdf_eval(m, wo, vec3(RL(0.0), RL(0.0), RL(1.0))), TIDE_PI);
    f = v_select(back, vec3(RL(0.0), RL(0.0), RL(0.0)), f);
    return v_select(diffuse, m.kd, f);
}

// shade at depth 0: the first hit's values into the AOV group of `slot` (zeros on a miss).
// wo: towards the viewer in the BRDF frame; ng, dir: the geometric normal and the ray.
TIDE_FN void aov_record(TIDE_PS_PARAMS uint slot, uint prim, uint depth, BrdfParams m, Vec3 wo,
                        Vec3 ng, Vec3 dir) {
    if (depth == 0u) {
        int hit = prim != TIDE_NO_HIT;
        real on = hit ? RL(1.0) : RL(0.0);
        Vec3 ns = ng;
#if TIDE_PS_HAS(SHADING_NORMALS)
        ns = vec3(ps_hit_snx[slot], ps_hit_sny[slot], ps_hit_snz[slot]);
#endif
        Vec3 n_side = ng;  // as shade_path's side test: ns with Mitsuba's rule (shade_common.h)
#if defined(TIDE_SHADING_NORMALS) && !defined(TIDE_TIDE_NORMALS)
        n_side = ns;
#endif
        int back = (m.flags & TIDE_BRDF_F_ONE_SIDED) != 0u && v_dot(n_side, dir) > RL(0.0);
        Vec3 a = v_scale(aov_albedo(m, wo, back), on);
        real u = RL(0.0), v = RL(0.0);
#if TIDE_PS_HAS(UV)
        u = ps_hit_u[slot];
        v = ps_hit_v[slot];
#endif
#ifdef TIDE_AOV_PACKED  // only the requested types, at their channels
        Vec3 p = vec3(ps_hit_px[slot], ps_hit_py[slot], ps_hit_pz[slot]);
        (void)p;
        (void)a;
        (void)u;
        (void)v;
#ifdef TIDE_AOV_AT_DEPTH
        aov_put(TIDE_PS_ARGS slot, TIDE_AOV_AT_DEPTH, hit ? ps_hit_t[slot] : RL(0.0));
#endif
#ifdef TIDE_AOV_AT_POSITION
        aov_put3(TIDE_PS_ARGS slot, TIDE_AOV_AT_POSITION, v_scale(p, on));
#endif
#ifdef TIDE_AOV_AT_GEO_NORMAL
        aov_put3(TIDE_PS_ARGS slot, TIDE_AOV_AT_GEO_NORMAL, v_scale(ng, on));
#endif
#ifdef TIDE_AOV_AT_SH_NORMAL
        aov_put3(TIDE_PS_ARGS slot, TIDE_AOV_AT_SH_NORMAL, v_scale(ns, on));
#endif
#ifdef TIDE_AOV_AT_UV
        aov_put(TIDE_PS_ARGS slot, TIDE_AOV_AT_UV, on * u);
        aov_put(TIDE_PS_ARGS slot, TIDE_AOV_AT_UV + 1u, on * v);
#endif
#ifdef TIDE_AOV_AT_ALBEDO
        aov_put3(TIDE_PS_ARGS slot, TIDE_AOV_AT_ALBEDO, a);
#endif
        // The channels no type takes (the types take 0 .. TIDE_AOV_USED - 1): defined zeros.
        for (uint k = TIDE_AOV_USED; k < TIDE_AOV_REAL_CHANNELS; ++k)
            aov_put(TIDE_PS_ARGS slot, k, RL(0.0));
#else
        ps_aov_t[slot] = hit ? ps_hit_t[slot] : RL(0.0);
        ps_aov_px[slot] = on * ps_hit_px[slot];
        ps_aov_py[slot] = on * ps_hit_py[slot];
        ps_aov_pz[slot] = on * ps_hit_pz[slot];
        ps_aov_nx[slot] = on * ng.x;
        ps_aov_ny[slot] = on * ng.y;
        ps_aov_nz[slot] = on * ng.z;
        ps_aov_snx[slot] = on * ns.x;
        ps_aov_sny[slot] = on * ns.y;
        ps_aov_snz[slot] = on * ns.z;
        ps_aov_u[slot] = on * u;
        ps_aov_v[slot] = on * v;
        ps_aov_r[slot] = a.x;
        ps_aov_g[slot] = a.y;
        ps_aov_b[slot] = a.z;
#endif
        ps_aov_prim[slot] = prim;
    }
}

// One AOV value in the film's fixed point (a non-finite one as 0).
TIDE_FN long aov_fixed(real v) {
    v = is_finite_bits(v) ? v : RL(0.0);
    return convert_long_rte(clamp(v, -TIDE_FILM_MAX_VALUE, TIDE_FILM_MAX_VALUE) *
                            TIDE_FILM_SUM_SCALE);
}

// accumulate: adds the AOV values of slot s to a pixel's sums; ids: per primitive (leaf
// order) its shape index and primitive index (Mitsuba's).
TIDE_FN void aov_add(TIDE_PS_PARAMS uint s, __global const uint* restrict ids, long* sum) {
    real v[TIDE_AOV_REAL_CHANNELS] = {ps_aov_t[s],   ps_aov_px[s],  ps_aov_py[s], ps_aov_pz[s],
                                      ps_aov_nx[s],  ps_aov_ny[s],  ps_aov_nz[s], ps_aov_snx[s],
                                      ps_aov_sny[s], ps_aov_snz[s], ps_aov_u[s],  ps_aov_v[s],
                                      ps_aov_r[s],   ps_aov_g[s],   ps_aov_b[s]};
    for (uint c = 0u; c < TIDE_AOV_REAL_CHANNELS; ++c) sum[c] = add_sat(sum[c], aov_fixed(v[c]));
    uint prim = ps_aov_prim[s];
    int hit = prim != TIDE_NO_HIT;
    uint k = hit ? prim : 0u;
    sum[TIDE_AOV_SHAPE] += hit ? (long)ids[2u * k] : 0;
    sum[TIDE_AOV_PRIM] += hit ? (long)ids[2u * k + 1u] : 0;
    sum[TIDE_AOV_HIT] += hit ? 1 : 0;
}
#endif
#endif
