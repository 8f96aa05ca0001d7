// shade_path: the shade stage for one path, the body of every shade_<type> kernel
// (kernels/shade_surface.inc, `type` a compile-time constant there, so the switches on it fold
// away) and of every megakernel bounce (kernels/megakernel.cl, `type` read from the material).
//
// For the path in `slot`, whose material has BRDF type `type` (shade_type_of), in named parts:
//   add_emission          the MIS-weighted emission when the ray hit an emitter (or escaped)
//   shading_point         the normals, frame and ray origin of the hit
//   direct_light          a next-event shadow ray to a light point (flag TIDE_PATH_SHADOW;
//                         not for delta-only models)
//   bsdf_bounce           the BRDF sample for the continuation, with Russian roulette
//                         (survival_probability; flag TIDE_PATH_ALIVE)
// and the path's flags at the end of shade_path.
// Inputs: the hit record of `slot`. Outputs: flags, rad, org/dir, tp, sh_*.
//
// Every part is force-inlined (TIDE_FN) straight-line code with masked stores and no early
// return, so PoCL can vectorize a shade kernel's loop over work-items (early returns become a
// switch the vectorizer rejects).
// OpenCL only: the path state is kernel parameters.
#ifndef TIDE_SHARED_SHADE_PATH_H
#define TIDE_SHARED_SHADE_PATH_H
#include "aov.h"
#include "mask.h"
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
#if defined(TIDE_EMIT_TEX) && !TIDE_PS_HAS(UV)
#error "textured emitters need TIDE_PSG_UV in TIDE_PS_GROUPS"
#endif
#if TIDE_ESTIMATOR != TIDE_ESTIMATOR_BSDF && !TIDE_PS_HAS(NEE)
#error "next-event estimation needs TIDE_PSG_NEE in TIDE_PS_GROUPS"
#endif

// The type whose shade code handles a hit on primitive `prim` (TIDE_NO_HIT for a miss) with
// material word `word`: the material's, and for escaped paths the scene's lowest type
// (TIDE_MISS_TYPE, set by the host), whose code adds the environment and ends them: in the
// wavefront that is the miss stage (kernels/miss.cl), which calls shade_path with that type
// and prim TIDE_NO_HIT as constants, so only the miss's code is left in it.
TIDE_FN uint shade_type_of(uint prim, uint word) {
    return prim != TIDE_NO_HIT ? TIDE_MAT_TYPE_OF(word) : TIDE_MISS_TYPE;
}

// Emission reached by the ray that found this hit (one-sided along the winding normal, or with
// TIDE_EMIT_SMOOTH along the interpolated one, as Mitsuba's area emitters), and
// the environment for escaped rays, added to the path's radiance. BRDF-sampled hits are
// weighted against the chance that next-event estimation at the previous vertex (the ray
// origin x) picked the same light and point or direction. Returns whether the contribution
// was NaN or Inf (it is then not added).
TIDE_FN int add_emission(TIDE_PS_PARAMS uint slot, uint prim, uint mi, uint depth, uint prev_flags,
                         Vec3 dir, Vec3 ng, Vec3 tp, __global const uint* restrict prim_light,
                         __global const float* restrict materials, uint mat_count,
                         TIDE_LIGHT_PARAMS, TIDE_TEX_PARAMS) {
    int hit = prim != TIDE_NO_HIT;
    Vec3 le = soa_vec3(materials, mat_count, TIDE_MAT_EMIT, mi);
#ifdef TIDE_EMIT_TEX  // a textured radiance: the texture at the hit's uv (lights.h, the same uv)
    real etex = TIDE_SOA(materials, mat_count, TIDE_MAT_EMIT_TEX, mi);
    if (etex >= RL(0.0))
        le = tex_eval(TIDE_TEX_ARGS, (uint)fmax(etex, RL(0.0)), ps_hit_u[slot], ps_hit_v[slot]);
#endif
    Vec3 n_emit = ng;
#ifdef TIDE_EMIT_SMOOTH  // Mitsuba's rule: the shading normal's side and cosine (lights.h)
    n_emit = vec3(ps_hit_snx[slot], ps_hit_sny[slot], ps_hit_snz[slot]);
#endif
    real cos_emit = -v_dot(n_emit, dir);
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
#ifdef TIDE_HIDE_EMITTERS
    emits = emits && depth != 0u;  // Mitsuba's hide_emitters: the camera sees no emitter
#endif
    int no_mis = depth == 0u || (prev_flags & TIDE_PATH_SPECULAR) != 0u;
    Vec3 prev_n =
        vec3(RL(0.0), RL(0.0), RL(1.0));  // the pick at x depends on these only by contribution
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
    return nan;
}

// Where a hit is shaded. Opaque models are two-sided (normal turned towards the viewer);
// transmissive ones keep the winding normal, so wo.z < 0 means inside. nf is the geometric
// normal of that side, which places ray origins (org); the BRDF frame uses the shading normal
// ns (shade_common.h has the two rules: Mitsuba's, Tide's with TIDE_TIDE_NORMALS).
typedef struct {
    Vec3 nf, ns;
    Frame frame;
    Vec3 wo;   // towards the viewer, in the frame
    Vec3 org;  // ray origin on nf's side
#ifdef TIDE_PERTURB
    Perturb pert;  // a normal or bump map's checks and weight (perturb_weight)
#endif
} ShadingPoint;

TIDE_FN ShadingPoint shading_point(TIDE_PS_PARAMS uint slot, uint type, Vec3 dir, Vec3 ng, Vec3 p) {
    ShadingPoint sp;
    sp.nf = brdf_is_transmissive(type) ? ng : facing_normal(ng, dir);
    sp.ns = sp.nf;
#ifdef TIDE_SHADING_NORMALS
    sp.ns = shading_normal(vec3(ps_hit_snx[slot], ps_hit_sny[slot], ps_hit_snz[slot]), sp.nf,
                           v_neg(dir), brdf_is_transmissive(type));
#endif
    sp.frame = frame_from_normal(sp.ns);
    sp.wo = frame_to_local(sp.frame, v_neg(dir));
    sp.org = offset_ray_origin(p, sp.nf);
    return sp;
}

#ifdef TIDE_ANISO_FRAME
// An anisotropic BRDF's axes follow the surface: the frame's tangent is dp/du made orthogonal
// to its normal (Mitsuba's shading frame); isotropic models keep frame_from_normal's, which
// gives them the same distribution.
TIDE_FN void aniso_shading_point(TIDE_PS_PARAMS uint slot, ShadingPoint* sp, uint flags, Vec3 dir) {
    Vec3 dpdu = vec3(ps_hit_dpdu_x[slot], ps_hit_dpdu_y[slot], ps_hit_dpdu_z[slot]);
    Frame f;
    f.n = sp->frame.n;
    f.t = v_select((flags & TIDE_BRDF_F_ANISO) != 0u, base_tangent(f.n, dpdu), sp->frame.t);
    f.b = v_select((flags & TIDE_BRDF_F_ANISO) != 0u, v_cross(f.n, f.t), sp->frame.b);
    sp->frame = f;
    sp->wo = frame_to_local(f, v_neg(dir));
}
#endif

#ifdef TIDE_PERTURB
// A normal or bump map (Mitsuba's normalmap, bumpmap: kernels/shared/perturb.h) turns the
// BRDF frame of material mi at the hit in `slot`; other materials keep theirs.
TIDE_FN void perturb_shading_point(TIDE_PS_PARAMS uint slot, ShadingPoint* sp, uint flags,
                                   __global const float* restrict materials, uint mat_count,
                                   uint mi, TIDE_TEX_PARAMS, Vec3 dir, Vec3 ng) {
    sp->pert.nb = sp->pert.np = sp->frame.n;
    sp->pert.a2 = RL(0.0);
    sp->pert.on = 0;
    if ((flags & (TIDE_BRDF_F_NORMAL_MAP | TIDE_BRDF_F_BUMP_MAP)) != 0u) {
        Vec3 n0 = ng, dpdu = vec3(ps_hit_dpdu_x[slot], ps_hit_dpdu_y[slot], ps_hit_dpdu_z[slot]);
        Vec3 dpdv = dpdu;
#ifdef TIDE_SHADING_NORMALS
        n0 = vec3(ps_hit_snx[slot], ps_hit_sny[slot], ps_hit_snz[slot]);
#endif
#if TIDE_PS_HAS(DPDV)
        dpdv = vec3(ps_hit_dpdv_x[slot], ps_hit_dpdv_y[slot], ps_hit_dpdv_z[slot]);
#endif
        Vec3 s0 = base_tangent(n0, dpdu), t0 = v_cross(n0, s0);
        Vec3 nl = perturbation(flags, materials, mat_count, mi, TIDE_TEX_ARGS, ps_hit_u[slot],
                               ps_hit_v[slot], dpdu, dpdv, s0, t0, n0, ng);
        Frame f = perturbed_frame(flags, nl, s0, t0, n0, dpdu, v_neg(dir), &sp->pert);
        sp->frame.t = f.t;
        sp->frame.b = f.b;
        sp->frame.n = f.n;
        sp->wo = frame_to_local(f, v_neg(dir));
    }
}
#endif

// Direct light by next-event estimation: a light picked by potential contribution (or by the
// static distribution light_cdf), a point or direction on it, the MIS-weighted contribution
// stored with the shadow ray in sh_* for connect. Returns whether there is a shadow ray; sets
// *pick_sum (the pick's normalisation, for the MIS weight of a light the continuation hits)
// and raises *nan on a NaN or Inf.
TIDE_FN int direct_light(TIDE_PS_PARAMS uint slot, BrdfParams m, uint type, ShadingPoint sp, Vec3 p,
                         Vec3 tp, int bounce, uint pixel, uint sample, uint depth, uint seed,
                         TIDE_LIGHT_PARAMS, TIDE_TEX_PARAMS, real* pick_sum, int* nan) {
    int shadow = 0;
#if TIDE_PS_HAS(NEE)
    int nee = TIDE_ESTIMATOR != TIDE_ESTIMATOR_BSDF;
    if (brdf_has_smooth_lobe(type) && nee) {
        Rand4 rl = sample_rand4(seed, pixel, sample, depth, TIDE_RNG_LIGHT);
        real pick = RL(0.0);
        uint li = pick_light(TIDE_LIGHT_ARGS, sp.org, sp.ns, rl.a, pick_sum, &pick);
        int picked = li != TIDE_NO_LIGHT;  // none can contribute (light BVH)
        li = picked ? li : 0u;
        pick = picked ? pick : RL(0.0);
        LightSample ls = light_sample(light_table, lights, TIDE_TEX_ARGS, li, sp.org, rl.b, rl.c);
        Vec3 wl = frame_to_local(sp.frame, ls.wi);
        Vec3 f = brdf_eval(m, sp.wo, wl);  // includes the cosine at the shading point
#ifdef TIDE_PERTURB
        f = v_scale(f, perturb_weight(sp.pert, ls.wi));
#endif
        real pdf_b = brdf_pdf(m, sp.wo, wl);
#ifdef TIDE_MASK
        f = v_scale(f, m.opacity);  // the mask's eval and pdf (mask.h)
        pdf_b *= m.opacity;
#endif
        // A transmissive model (rough glass) takes light from either side; an opaque one from
        // its front only.
        int through = brdf_is_transmissive(type) && wl.z < RL(0.0);
        shadow = bounce && lights.count > 0u && ls.valid && pick > RL(0.0) &&
                 (wl.z > RL(0.0) || through) && v_max_component(f) > RL(0.0) &&
                 same_side(ls.wi, sp.nf, wl.z);
        if (shadow) {
            // A shadow ray below the geometric surface (through it, or with Mitsuba's rule
            // below it but above the shading horizon) leaves from its other side, as
            // bsdf_bounce's.
            Vec3 o = v_select(leaves_below(ls.wi, sp.nf, wl.z), offset_ray_origin(p, v_neg(sp.nf)),
                              sp.org);
            real pdf_l = pick * ls.pdf;
            real k = nee_mis_weight(ls.delta, pdf_l, pdf_b) / pdf_l;
            real removed = RL(0.0);
            Vec3 c = clamp_contribution(v_scale(v_mul(v_mul(tp, f), ls.le), k), &removed);
            int ok = v_is_finite(c) & is_finite_bits(removed) & v_is_finite(ls.target);
            *nan |= !ok;
            shadow = ok;
            ps_sh_org_x[slot] = o.x;
            ps_sh_org_y[slot] = o.y;
            ps_sh_org_z[slot] = o.z;
            ps_sh_dir_x[slot] = ls.target.x - o.x;
            ps_sh_dir_y[slot] = ls.target.y - o.y;
            ps_sh_dir_z[slot] = ls.target.z - o.z;
            ps_sh_r[slot] = c.x;
            ps_sh_g[slot] = c.y;
            ps_sh_b[slot] = c.z;
#if TIDE_PS_HAS(CLAMP)
            ps_sh_clamped[slot] = removed;
#endif
        }
    }
#endif
    return shadow;
}

// Russian roulette: from rr_depth on, a path survives a bounce with the largest component of
// the sample weight (the albedo for Lambert, as in the lecture: Bikker, "BRDFs",
// docs/brdfs.md), counting refraction's 1 / eta^2 out so glass does not end paths, and at
// most 0.95 as in Mitsuba, so that every path ends where max_depth is unlimited (its default).
TIDE_FN real survival_probability(BrdfSample s, uint depth, uint rr_depth) {
    return depth + 1u >= rr_depth ? fmin(RL(0.95), v_max_component(s.weight) * s.eta * s.eta)
                                  : RL(1.0);
}

// The BRDF bounce: samples the BRDF for the continuation ray and applies Russian roulette; a
// surviving path's ray, throughput and MIS state are stored. Returns its flags
// (TIDE_PATH_ALIVE, TIDE_PATH_SPECULAR after a delta lobe), 0 where the path ends; raises
// *nan on a NaN or Inf (which ends it).
TIDE_FN uint bsdf_bounce(TIDE_PS_PARAMS uint slot, BrdfParams m, ShadingPoint sp, Vec3 p, Vec3 tp,
                         int bounce, uint pixel, uint sample, uint depth, uint rr_depth, uint seed,
                         real pick_sum, int* nan) {
    Rand4 rb = sample_rand4(seed, pixel, sample, depth, TIDE_RNG_BSDF);
    BrdfSample s = brdf_sample(m, sp.wo, rb.a, rb.b, rb.c);
#ifdef TIDE_MASK
    s = mask_sample(s, sp.wo, m.opacity, m.cross);
#endif
    Vec3 wi = frame_to_world(sp.frame, s.wi);
#ifdef TIDE_PERTURB
#ifdef TIDE_MASK_PERTURB
    // A mask's crossing (mask.h) is no direction of the map's BSDF: weight 1, and below nf
    // (same_side) whatever its cosine in the perturbed frame.
    s.weight = v_scale(s.weight, m.cross ? RL(1.0) : perturb_weight(sp.pert, wi));
    s.wi.z = m.cross ? -RL(1.0) : s.wi.z;
#else
    s.weight = v_scale(s.weight, perturb_weight(sp.pert, wi));
#endif
#endif
    real q = survival_probability(s, depth, rr_depth);
    Vec3 tp_next = v_scale(v_mul(tp, s.weight), RL(1.0) / q);
    int cont = bounce && s.lobe != 0u && rb.d < q;
    int cont_ok = v_is_finite(tp_next) & v_is_finite(wi) & is_finite_bits(s.pdf);
    *nan |= cont && !cont_ok;
    int alive = cont && cont_ok && v_max_component(tp_next) > RL(0.0) &&
                same_side(wi, sp.nf, s.wi.z) && !*nan;
    if (alive) {
        // Leave on wi's side; a component-wise select (a whole-struct one stops the vectorizer).
        Vec3 o = v_select(v_dot(wi, sp.nf) < RL(0.0), offset_ray_origin(p, v_neg(sp.nf)), sp.org);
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
        ps_prev_nx[slot] = sp.ns.x;  // for the pick probability of a light this ray hits
        ps_prev_ny[slot] = sp.ns.y;
        ps_prev_nz[slot] = sp.ns.z;
        ps_pick_sum[slot] = pick_sum;
#endif
        ps_depth[slot] = depth + 1u;
    }
    uint specular = (s.lobe & TIDE_LOBE_DELTA) != 0u ? TIDE_PATH_SPECULAR : 0u;
    return alive ? TIDE_PATH_ALIVE | specular : 0u;
}

// The shade stage for one path: emission, direct light, the BRDF bounce, then the path's
// flags. A NaN or Inf in a contribution, the throughput or the direction ends the path here:
// what it carried so far is kept, the bad value never leaves this kernel (flag TIDE_PATH_NAN).
// `prim` is the slot's ps_hit_prim, passed so that the miss stage's constant folds.
TIDE_FN void shade_path(TIDE_PS_PARAMS uint slot, uint type, uint word, uint prim,
                        __global const uint* restrict prim_light,
                        __global const float* restrict materials, uint mat_count, TIDE_LIGHT_PARAMS,
                        TIDE_TEX_PARAMS, uint max_depth, uint rr_depth, uint seed) {
    int hit = prim != TIDE_NO_HIT;
    uint mi = ps_hit_mat[slot];
    BrdfParams m = material_params(materials, mat_count, word, mi);
    m.type = type;
#ifdef TIDE_MESH_ATTR
    Vec3 attr = vec3(ps_hit_attr_r[slot], ps_hit_attr_g[slot], ps_hit_attr_b[slot]);
#endif
#ifdef TIDE_TEXTURES
    apply_textures(&m, materials, mat_count, mi, TIDE_TEX_ARGS, ps_hit_u[slot],
                   ps_hit_v[slot] TIDE_ATTR_ARG);
#endif
    uint depth = ps_depth[slot], pixel = ps_pixel[slot], sample = ps_sample[slot];
    uint prev_flags = ps_flags[slot];
    Vec3 dir = vec3(ps_dir_x[slot], ps_dir_y[slot], ps_dir_z[slot]);
    Vec3 ng = vec3(ps_hit_nx[slot], ps_hit_ny[slot], ps_hit_nz[slot]);
    Vec3 p = vec3(ps_hit_px[slot], ps_hit_py[slot], ps_hit_pz[slot]);
    Vec3 tp = vec3(ps_tp_r[slot], ps_tp_g[slot], ps_tp_b[slot]);

    int nan = add_emission(TIDE_PS_ARGS slot, prim, mi, depth, prev_flags, dir, ng, tp, prim_light,
                           materials, mat_count, TIDE_LIGHT_ARGS, TIDE_TEX_ARGS);
    int bounce = hit && depth + 2u <= max_depth;  // a longer path may still reach the film
#ifdef TIDE_MASK
    m.cross = mask_crosses(m.opacity, bounce, seed, pixel, sample, depth);  // mask.h
#endif
#ifdef TIDE_MASK_SEEN
    uint seen = mask_seen(hit, bounce, m.cross, soa_vec3(materials, mat_count, TIDE_MAT_EMIT, mi));
#endif
#ifdef TIDE_ONE_SIDED
    // A one-sided material (Mitsuba's opaque BSDFs outside a twosided) seen from behind its
    // winding normal reflects nothing: the path ends there (docs/numerics.md, "Sides"). With
    // Mitsuba's rule the side is the shading normal's (shade_common.h).
    Vec3 n_side = ng;
#if defined(TIDE_SHADING_NORMALS) && !defined(TIDE_TIDE_NORMALS)
    n_side = vec3(ps_hit_snx[slot], ps_hit_sny[slot], ps_hit_snz[slot]);
#endif
    bounce = bounce && !((m.flags & TIDE_BRDF_F_ONE_SIDED) != 0u && v_dot(n_side, dir) > RL(0.0));
#endif
    ShadingPoint sp = shading_point(TIDE_PS_ARGS slot, type, dir, ng, p);
#ifdef TIDE_ANISO_FRAME
    aniso_shading_point(TIDE_PS_ARGS slot, &sp, m.flags, dir);
#endif
#ifdef TIDE_AOV
    aov_record(TIDE_PS_ARGS slot, prim, depth, m, sp.wo, ng, dir);  // Mitsuba's aov (aov.h)
#endif
#ifdef TIDE_PERTURB
    perturb_shading_point(TIDE_PS_ARGS slot, &sp, m.flags, materials, mat_count, mi, TIDE_TEX_ARGS,
                          dir, ng);
#endif
    real pick_sum = RL(0.0);
    int shadow = direct_light(TIDE_PS_ARGS slot, m, type, sp, p, tp, bounce, pixel, sample, depth,
                              seed, TIDE_LIGHT_ARGS, TIDE_TEX_ARGS, &pick_sum, &nan);
#ifdef TIDE_MASK
    bounce = bounce || m.cross;  // a crossing goes on from either side, one-sided or not
#endif
    uint alive = bsdf_bounce(TIDE_PS_ARGS slot, m, sp, p, tp, bounce, pixel, sample, depth,
                             rr_depth, seed, pick_sum, &nan);
    uint nan_flag = nan ? TIDE_PATH_NAN : (prev_flags & TIDE_PATH_NAN);
#ifdef TIDE_MASK_SEEN
    nan_flag |= seen | (prev_flags & TIDE_PATH_SEEN);  // kept to the end as TIDE_PATH_NAN
#endif
    ps_flags[slot] = alive | (shadow && !nan ? TIDE_PATH_SHADOW : 0u) | nan_flag;
}
#endif
#endif
