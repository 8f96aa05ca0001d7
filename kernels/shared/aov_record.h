// The aov integrator's packed layout (aov.h): aov_put writes one real channel of a path's AOV
// record, and aov_record_dp records the first hit's dp/du and dp/dv (extend_path.h). A header
// of its own, included by extend_path.h whatever the scene (its content is compiled only with
// TIDE_AOV_PACKED), so that extend does not take in aov.h and the BRDFs.
#ifndef TIDE_SHARED_AOV_RECORD_H
#define TIDE_SHARED_AOV_RECORD_H
#include "path_state.h"
#include "vec.h"

#if defined(TIDE_AOV_AT_DP_DU) || defined(TIDE_AOV_AT_DP_DV)
#define TIDE_AOV_DP  // extend computes dp/du and dp/dv for the aov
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

#ifdef TIDE_AOV_DP
// extend at depth 0: the first hit's dp/du and dp/dv (zero on a miss, as Mitsuba's) into their
// channels.
TIDE_FN void aov_record_dp(TIDE_PS_PARAMS uint slot, int hit, Vec3 dpdu, Vec3 dpdv) {
    if (ps_depth[slot] == 0u) {
        real on = hit ? RL(1.0) : RL(0.0);
        (void)dpdu;
        (void)dpdv;
#ifdef TIDE_AOV_AT_DP_DU
        aov_put3(TIDE_PS_ARGS slot, TIDE_AOV_AT_DP_DU, v_scale(dpdu, on));
#endif
#ifdef TIDE_AOV_AT_DP_DV
        aov_put3(TIDE_PS_ARGS slot, TIDE_AOV_AT_DP_DV, v_scale(dpdv, on));
#endif
    }
}
#endif
#endif
#endif
