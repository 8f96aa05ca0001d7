// connect: any-hit test of every shadow ray in the shadow queue; an unoccluded ray adds its
// precomputed contribution sh_rgb to the path's radiance, unless the sum would be NaN or Inf
// (shade wrote finite values, so only an overflow can do that): then it is dropped and counted.
// Inputs: shadow queue[0, n) of slots; their sh_org/sh_dir (tmax 1). Outputs: rad_rgb, clamped,
// counters (nan_connect).
#include "shared/bvh.h"
#include "shared/path_state.h"

__kernel void connect(TIDE_PS_PARAMS __global const uint* restrict queue, uint n,
                      __global const BvhNode* restrict nodes,
                      __global const Triangle* restrict tris,
                      __global const uint* restrict prim_info,
                      __global Counters* restrict counters) {
#if TIDE_PS_HAS(NEE)
    uint i = get_global_id(0);
    if (i >= n) return;
    uint slot = queue[i];
    Vec3 org = vec3(ps_sh_org_x[slot], ps_sh_org_y[slot], ps_sh_org_z[slot]);
    Vec3 dir = vec3(ps_sh_dir_x[slot], ps_sh_dir_y[slot], ps_sh_dir_z[slot]);
    Hit h = bvh_trace(nodes, tris, prim_info, org, dir, RL(1.0), 1);
    if (h.prim != TIDE_NO_HIT) return;
    Vec3 rad = vec3(ps_rad_r[slot] + ps_sh_r[slot], ps_rad_g[slot] + ps_sh_g[slot],
                    ps_rad_b[slot] + ps_sh_b[slot]);
    if (!v_is_finite(rad)) {
        atomic_inc(&counters->nan_connect);
        return;
    }
    ps_rad_r[slot] = rad.x;
    ps_rad_g[slot] = rad.y;
    ps_rad_b[slot] = rad.z;
#if TIDE_PS_HAS(CLAMP)
    ps_clamped[slot] += ps_sh_clamped[slot];
#endif
#endif
}
