// The aov integrator's packed layout (aov.h): aov_put writes one real channel of a path's AOV
// record, and aov_record_dp records the first hit's dp/du, dp/dv and uv partials
// (extend_path.h). A header
// of its own, included by extend_path.h whatever the scene (its content is compiled only with
// TIDE_AOV_PACKED), so that extend does not take in aov.h and the BRDFs.
#ifndef TIDE_SHARED_AOV_RECORD_H
#define TIDE_SHARED_AOV_RECORD_H
#include "path_state.h"
#include "vec.h"

#if defined(TIDE_AOV_AT_DP_DU) || defined(TIDE_AOV_AT_DP_DV) || defined(TIDE_AOV_AT_DUV_DX) || \
    defined(TIDE_AOV_AT_DUV_DY)
#define TIDE_AOV_DP  // extend computes dp/du and dp/dv for the aov
#endif
#if defined(TIDE_AOV_AT_DUV_DX) || defined(TIDE_AOV_AT_DUV_DY)
#define TIDE_AOV_DUV
#ifndef TIDE_AOV_DIFF_SCALE
#error "duv_dx and duv_dy need the camera's ray differentials (aov_differential_options)"
#endif
#endif

#if defined(__OPENCL_C_VERSION__) && defined(TIDE_AOV) && defined(TIDE_AOV_PACKED)
// Channel k of slot's AOV record (the group's fields in channel order); k is a constant where
// it is called, so the switch folds away.
TIDE_FN void aov_put(TIDE_PS_PARAMS uint slot, uint k, real v) {
    switch (k) {
        case 0u:
            ps_aov_t[slot] = v;
            break;
        case 1u:
            ps_aov_px[slot] = v;
            break;
        case 2u:
            ps_aov_py[slot] = v;
            break;
        case 3u:
            ps_aov_pz[slot] = v;
            break;
        case 4u:
            ps_aov_nx[slot] = v;
            break;
        case 5u:
            ps_aov_ny[slot] = v;
            break;
        case 6u:
            ps_aov_nz[slot] = v;
            break;
        case 7u:
            ps_aov_snx[slot] = v;
            break;
        case 8u:
            ps_aov_sny[slot] = v;
            break;
        case 9u:
            ps_aov_snz[slot] = v;
            break;
        case 10u:
            ps_aov_u[slot] = v;
            break;
        case 11u:
            ps_aov_v[slot] = v;
            break;
        case 12u:
            ps_aov_r[slot] = v;
            break;
        case 13u:
            ps_aov_g[slot] = v;
            break;
        default:
            ps_aov_b[slot] = v;
            break;
    }
}
TIDE_FN void aov_put3(TIDE_PS_PARAMS uint slot, uint k, Vec3 v) {
    aov_put(TIDE_PS_ARGS slot, k, v.x);
    aov_put(TIDE_PS_ARGS slot, k + 1u, v.y);
    aov_put(TIDE_PS_ARGS slot, k + 2u, v.z);
}

#ifdef TIDE_AOV_DUV
// Mitsuba's uv partials (SurfaceInteraction::compute_uv_partials) of a hit at p with normal n
// and derivatives dpdu, dpdv, seen by the camera ray org + t dir: its ray differentials (the
// next pixel's rays in x and y, from the same origin, their directions d / (d . fwd) + dx
// renormalized, scaled by TIDE_AOV_DIFF_SCALE = 1 / sqrt(spp) about the ray) meet the tangent
// plane at p + dp_dx, p + dp_dy, which are solved for the uv change in the least-squares
// sense; a zero dpdu or dpdv gives 0.
typedef struct {
    real ux, vx, uy, vy;  // du/dx, dv/dx, du/dy, dv/dy
} AovUvPartials;
TIDE_FN AovUvPartials aov_uv_partials(Vec3 org, Vec3 dir, Vec3 p, Vec3 n, Vec3 dpdu, Vec3 dpdv) {
    Vec3 fwd = vec3(TIDE_AOV_FWD_X, TIDE_AOV_FWD_Y, TIDE_AOV_FWD_Z);
    Vec3 dd = v_scale(dir, RL(1.0) / v_dot(dir, fwd));
    Vec3 dx = v_normalize(v_add(dd, vec3(TIDE_AOV_DX_X, TIDE_AOV_DX_Y, TIDE_AOV_DX_Z)));
    Vec3 dy = v_normalize(v_add(dd, vec3(TIDE_AOV_DY_X, TIDE_AOV_DY_Y, TIDE_AOV_DY_Z)));
    dx = v_add(dir, v_scale(v_sub(dx, dir), TIDE_AOV_DIFF_SCALE));
    dy = v_add(dir, v_scale(v_sub(dy, dir), TIDE_AOV_DIFF_SCALE));
    real d = v_dot(n, p) - v_dot(n, org);
    Vec3 pdx = v_sub(v_add(v_scale(dx, d / v_dot(n, dx)), org), p);
    Vec3 pdy = v_sub(v_add(v_scale(dy, d / v_dot(n, dy)), org), p);
    real a00 = v_dot(dpdu, dpdu), a01 = v_dot(dpdu, dpdv), a11 = v_dot(dpdv, dpdv);
    real inv = RL(1.0) / (a00 * a11 - a01 * a01);
    inv = is_finite_bits(inv) ? inv : RL(0.0);
    real b0x = v_dot(dpdu, pdx), b1x = v_dot(dpdv, pdx);
    real b0y = v_dot(dpdu, pdy), b1y = v_dot(dpdv, pdy);
    AovUvPartials r;
    r.ux = (a11 * b0x - a01 * b1x) * inv;
    r.vx = (a00 * b1x - a01 * b0x) * inv;
    r.uy = (a11 * b0y - a01 * b1y) * inv;
    r.vy = (a00 * b1y - a01 * b0y) * inv;
    return r;
}
#endif

#ifdef TIDE_AOV_DP
// extend at depth 0: the first hit's dp/du and dp/dv, and the uv partials, into their channels
// (zero on a miss, as Mitsuba's); p, ng: the hit's point and geometric normal.
TIDE_FN void aov_record_dp(TIDE_PS_PARAMS uint slot, int hit, Vec3 p, Vec3 ng, Vec3 dpdu,
                           Vec3 dpdv) {
    if (ps_depth[slot] == 0u) {
        real on = hit ? RL(1.0) : RL(0.0);
        (void)p;
        (void)ng;
        (void)dpdu;
        (void)dpdv;
#ifdef TIDE_AOV_AT_DP_DU
        aov_put3(TIDE_PS_ARGS slot, TIDE_AOV_AT_DP_DU, v_scale(dpdu, on));
#endif
#ifdef TIDE_AOV_AT_DP_DV
        aov_put3(TIDE_PS_ARGS slot, TIDE_AOV_AT_DP_DV, v_scale(dpdv, on));
#endif
#ifdef TIDE_AOV_DUV
        Vec3 org = vec3(ps_org_x[slot], ps_org_y[slot], ps_org_z[slot]);
        Vec3 dir = vec3(ps_dir_x[slot], ps_dir_y[slot], ps_dir_z[slot]);
        AovUvPartials duv = aov_uv_partials(org, dir, p, ng, dpdu, dpdv);
        (void)duv;
#endif
#ifdef TIDE_AOV_AT_DUV_DX
        aov_put(TIDE_PS_ARGS slot, TIDE_AOV_AT_DUV_DX, hit ? duv.ux : RL(0.0));
        aov_put(TIDE_PS_ARGS slot, TIDE_AOV_AT_DUV_DX + 1u, hit ? duv.vx : RL(0.0));
#endif
#ifdef TIDE_AOV_AT_DUV_DY
        aov_put(TIDE_PS_ARGS slot, TIDE_AOV_AT_DUV_DY, hit ? duv.uy : RL(0.0));
        aov_put(TIDE_PS_ARGS slot, TIDE_AOV_AT_DUV_DY + 1u, hit ? duv.vy : RL(0.0));
#endif
    }
}
#endif
#endif
#endif
