// shade_path: the shade stage for one path, the body of every shade_<type> kernel
// (kernels/shade_surface.inc, `type` a compile-time constant there, so the switches on it fold
// away) and of every megakernel bounce (kernels/megakernel.cl, `type` read from the material).
//
// For the path in `slot`, whose material has BRDF type `type` (shade_type_of): adds the
// MIS-weighted emission when the ray hit an emitter, prepares a next-event shadow ray to a
// light point (flag TIDE_PATH_SHADOW; not for delta-only models), samples the BRDF for the
// continuation and applies Russian roulette (flag TIDE_PATH_ALIVE).
// Inputs: the hit record of `slot`. Outputs: flags, rad, org/dir, tp, sh_*.
//
// Straight-line code with masked stores and no return, so PoCL can vectorize a shade kernel's
// loop over work-items (early returns become a switch the vectorizer rejects).
// OpenCL only: the path state is kernel parameters.
#ifndef TIDE_SHARED_SHADE_PATH_H
#define TIDE_SHARED_SHADE_PATH_H
#include "shade_common.h"

#ifdef __OPENCL_C_VERSION__
// The path-state groups these options need (kernels/shared/path_state.h).
#if TIDE_ESTIMATOR == TIDE_ESTIMATOR_MIS && !TIDE_PS_HAS(MIS)
#error "the MIS estimator needs TIDE_PSG_MIS in TIDE_PS_GROUPS"
#endif
#if TIDE_ESTIMATOR == TIDE_ESTIMATOR_MIS && \
    (defined(TIDE_PICK_CONTRIBUTION) || defined(TIDE_PICK_BVH)) && !TIDE_PS_HAS(PICK)
#error "MIS with contribution picking needs TIDE_PSG_PICK in TIDE_PS_GROUPS"
#endif
#if TIDE_ESTIMATOR != TIDE_ESTIMATOR_BSDF && !TIDE_PS_HAS(NEE)
#error "next-event estimation needs TIDE_PSG_NEE in TIDE_PS_GROUPS"
#endif

// The type whose shade code handles a hit on primitive `prim` (TIDE_NO_HIT for a miss) with
// material word `word`: the material's, and for escaped paths the scene's lowest type
// (TIDE_MISS_TYPE, set by the host), whose code adds the environment and ends them.
TIDE_FN uint shade_type_of(uint prim, uint word) {
    return prim != TIDE_NO_HIT ? TIDE_MAT_TYPE_OF(word) : TIDE_MISS_TYPE;
}

TIDE_FN void shade_path(TIDE_PS_PARAMS uint slot, uint type, uint word,
                        __global const uint* restrict prim_light,
                        __global const float* restrict materials, uint mat_count, TIDE_LIGHT_PARAMS,
                        TIDE_TEX_PARAMS, uint max_depth, uint rr_depth, uint seed) {
    uint prim = ps_hit_prim[slot];
    int hit = prim != TIDE_NO_HIT;
    uint mi = ps_hit_mat[slot];
    BrdfParams m = material_params(materials, mat_count, word, mi);
    m.type = type;
#ifdef TIDE_TEXTURES
    apply_textures(&m, materials, mat_count, mi, TIDE_TEX_ARGS, ps_hit_u[slot], ps_hit_v[slot]);
#endif
    uint depth = ps_depth[slot], pixel = ps_pixel[slot], sample = ps_sample[slot];
    uint prev_flags = ps_flags[slot];
    Vec3 dir = vec3(ps_dir_x[slot], ps_dir_y[slot], ps_dir_z[slot]);
    Vec3 ng = vec3(ps_hit_nx[slot], ps_hit_ny[slot], ps_hit_nz[slot]);
    Vec3 p = vec3(ps_hit_px[slot], ps_hit_py[slot], ps_hit_pz[slot]);
    Vec3 tp = vec3(ps_tp_r[slot], ps_tp_g[slot], ps_tp_b[slot]);

    // Emission, one-sided along the winding normal, and the environment for escaped rays.
    // BRDF-sampled hits are weighted against the chance that next-event estimation at the
    // previous vertex (ray origin x) picked the same light and point or direction.
    Vec3 le = soa_vec3(materials, mat_count, TIDE_MAT_EMIT, mi);
    real cos_emit = -v_dot(ng, dir);
    real t = ps_hit_t[slot];
    int emits = hit && cos_emit > RL(0.0) && v_max_component(le) > RL(0.0);
    real pdf_light = RL(0.0);
    uint li_hit = emits ? prim_light[prim] : TIDE_NO_LIGHT;
    Vec3 x = vec3(ps_org_x[slot], ps_org_y[slot], ps_org_z[slot]);
    if (li_hit != TIDE_NO_LIGHT)
        pdf_light = light_pdf_hit(light_table, lights.count, li_hit, x, t * t, cos_emit);
#ifdef TIDE_ENVIRONMENT
    if (!hit) {
        le = env_radiance(light_table, lights, TIDE_TEX_ARGS, dir);
        li_hit = lights.env_light;
        pdf_light = env_pdf(TIDE_TEX_ARGS, lights, dir);
        emits = 1;
    }
#endif
    int no_mis = depth == 0u || (prev_flags & TIDE_PATH_SPECULAR) != 0u;
    Vec3 prev_n = vec3(RL(0.0), RL(0.0), RL(1.0));  // the pick at x depends on these only by contribution
    real prev_sum = RL(0.0), pdf_prev = RL(0.0);
#if TIDE_PS_HAS(PICK)
    prev_n = vec3(ps_prev_nx[slot], ps_prev_ny[slot], ps_prev_nz[slot]);
    prev_sum = ps_pick_sum[slot];
#endif
#if TIDE_PS_HAS(MIS)
    pdf_prev = ps_pdf_prev[slot];
#endif
    if (!no_mis && li_hit != TIDE_NO_LIGHT)
        pdf_light *= pick_probability(TIDE_LIGHT_ARGS, li_hit, x, prev_n, prev_sum);
    real w_emit = bsdf_mis_weight(no_mis, pdf_prev, pdf_light);
    // A NaN or Inf in a contribution, the throughput or the direction ends the path here: what
    // it carried so far is kept, the bad value never leaves this kernel (flag TIDE_PATH_NAN).
    int nan = 0;
    if (emits) {
        Vec3 c = v_scale(v_mul(tp, le), w_emit);
        real removed = RL(0.0);
        Vec3 clamped = clamp_contribution(c, &removed);
        int camera = depth == 0u;  // emitters the camera sees directly are never fireflies
        c = v_select(camera, c, clamped);
        removed = camera ? RL(0.0) : removed;
        int ok = v_is_finite(c) & is_finite_bits(removed);
        nan = !ok;
        c = v_select(ok, c, vec3(RL(0.0), RL(0.0), RL(0.0)));
        removed = ok ? removed : RL(0.0);
        ps_rad_r[slot] += c.x;
        ps_rad_g[slot] += c.y;
        ps_rad_b[slot] += c.z;
#if TIDE_PS_HAS(CLAMP)
        ps_clamped[slot] += removed;
#endif
    }
    int bounce = hit && depth + 2u <= max_depth;  // a longer path may still reach the film

    // Frame: opaque models are two-sided (normal turned towards the viewer); transmissive
    // ones keep the winding normal, so wo.z < 0 means inside. nf is the geometric normal of
    // that side, which places ray origins; the BRDF frame uses the shading normal
    // (shade_common.h has the rule).
    Vec3 nf = brdf_is_transmissive(type) ? ng : facing_normal(ng, dir);
    Vec3 ns = nf;
#ifdef TIDE_SHADING_NORMALS
    ns = shading_normal(vec3(ps_hit_snx[slot], ps_hit_sny[slot], ps_hit_snz[slot]), nf, v_neg(dir));
#endif
    Frame frame = frame_from_normal(ns);
    Vec3 wo = frame_to_local(frame, v_neg(dir));
    Vec3 org = offset_ray_origin(p, nf);

    // Next-event estimation: a light picked by potential contribution (or by the static
    // distribution light_cdf), a point or direction on it.
    int shadow = 0;
    real pick_sum = RL(0.0);
#if TIDE_PS_HAS(NEE)
    int nee = TIDE_ESTIMATOR != TIDE_ESTIMATOR_BSDF;
    if (brdf_has_smooth_lobe(type) && nee) {
        Rand4 rl = sample_rand4(seed, pixel, sample, depth, TIDE_RNG_LIGHT);
        real pick = RL(0.0);
        uint li = pick_light(TIDE_LIGHT_ARGS, org, ns, rl.a, &pick_sum, &pick);
        int picked = li != TIDE_NO_LIGHT;  // none can contribute (light BVH)
        li = picked ? li : 0u;
        pick = picked ? pick : RL(0.0);
        LightSample ls = light_sample(light_table, lights, TIDE_TEX_ARGS, li, org, rl.b, rl.c);
        Vec3 wl = frame_to_local(frame, ls.wi);
        Vec3 f = brdf_eval(m, wo, wl);  // includes the cosine at the shading point
        real pdf_b = brdf_pdf(m, wo, wl);
        shadow = bounce && lights.count > 0u && ls.valid && pick > RL(0.0) && wl.z > RL(0.0) &&
                 v_max_component(f) > RL(0.0) && same_side(ls.wi, nf, wl.z);
        if (shadow) {
            real pdf_l = pick * ls.pdf;
            real k = nee_mis_weight(ls.delta, pdf_l, pdf_b) / pdf_l;
            real removed = RL(0.0);
            Vec3 c = clamp_contribution(v_scale(v_mul(v_mul(tp, f), ls.le), k), &removed);
            int ok = v_is_finite(c) & is_finite_bits(removed) & v_is_finite(ls.target);
            nan |= !ok;
            shadow = ok;
            ps_sh_org_x[slot] = org.x;
            ps_sh_org_y[slot] = org.y;
            ps_sh_org_z[slot] = org.z;
            ps_sh_dir_x[slot] = ls.target.x - org.x;
            ps_sh_dir_y[slot] = ls.target.y - org.y;
            ps_sh_dir_z[slot] = ls.target.z - org.z;
            ps_sh_r[slot] = c.x;
            ps_sh_g[slot] = c.y;
            ps_sh_b[slot] = c.z;
#if TIDE_PS_HAS(CLAMP)
            ps_sh_clamped[slot] = removed;
#endif
        }
    }
#endif

    // Continuation: sample the BRDF. Russian roulette from rr_depth on survives with the
    // largest component of the sample weight (the albedo for Lambert, as in the lecture:
    // Bikker, "BRDFs", docs/brdfs.md), counting refraction's 1 / eta^2 out so glass does not
    // end paths.
    Rand4 rb = sample_rand4(seed, pixel, sample, depth, TIDE_RNG_BSDF);
    BrdfSample s = brdf_sample(m, wo, rb.a, rb.b, rb.c);
    Vec3 wi = frame_to_world(frame, s.wi);
    real q = depth + 1u >= rr_depth ? fmin(RL(1.0), v_max_component(s.weight) * s.eta * s.eta) : RL(1.0);
    Vec3 tp_next = v_scale(v_mul(tp, s.weight), RL(1.0) / q);
    int cont = bounce && s.lobe != 0u && rb.d < q;
    int cont_ok = v_is_finite(tp_next) & v_is_finite(wi) & is_finite_bits(s.pdf);
    nan |= cont && !cont_ok;
    int alive =
        cont && cont_ok && v_max_component(tp_next) > RL(0.0) && same_side(wi, nf, s.wi.z) && !nan;
    if (alive) {
        // Leave on wi's side; a component-wise select (a whole-struct one stops the vectorizer).
        Vec3 o = v_select(v_dot(wi, nf) < RL(0.0), offset_ray_origin(p, v_neg(nf)), org);
        ps_org_x[slot] = o.x;
        ps_org_y[slot] = o.y;
        ps_org_z[slot] = o.z;
        ps_dir_x[slot] = wi.x;
        ps_dir_y[slot] = wi.y;
        ps_dir_z[slot] = wi.z;
        ps_tp_r[slot] = tp_next.x;
        ps_tp_g[slot] = tp_next.y;
        ps_tp_b[slot] = tp_next.z;
#if TIDE_PS_HAS(MIS)
        ps_pdf_prev[slot] = s.pdf;
#endif
#if TIDE_PS_HAS(PICK)
        ps_prev_nx[slot] = ns.x;  // for the pick probability of a light this ray hits
        ps_prev_ny[slot] = ns.y;
        ps_prev_nz[slot] = ns.z;
        ps_pick_sum[slot] = pick_sum;
#endif
        ps_depth[slot] = depth + 1u;
    }
    uint specular = (s.lobe & TIDE_LOBE_DELTA) != 0u ? TIDE_PATH_SPECULAR : 0u;
    uint nan_flag = nan ? TIDE_PATH_NAN : (prev_flags & TIDE_PATH_NAN);
    ps_flags[slot] = (alive ? TIDE_PATH_ALIVE | specular : 0u) |
                     (shadow && !nan ? TIDE_PATH_SHADOW : 0u) | nan_flag;
}
#endif
#endif
