// connect_path: the any-hit test of one path's shadow ray, the body of the connect stage
// (kernels/connect.cl) and of every megakernel bounce with a shadow ray (kernels/megakernel.cl).
// Reads sh_org/sh_dir of `slot` (tmax 1); when unoccluded, adds the precomputed contribution
// sh_rgb to its radiance, unless the sum would be NaN or Inf (shade wrote finite values, so
// only an overflow can do that): then it is dropped and counted (counters->nan_connect).
// OpenCL only: the path state is kernel parameters.
#ifndef TIDE_SHARED_CONNECT_PATH_H
#define TIDE_SHARED_CONNECT_PATH_H
#include "bvh.h"
#include "path_state.h"
#include "scene_types.h"

#ifdef __OPENCL_C_VERSION__
TIDE_FN void connect_path(TIDE_PS_PARAMS uint slot, __global const BvhNode* restrict nodes,
                          __global const Triangle* restrict tris,
                          __global const uint* restrict prim_info TIDE_INSTANCE_PARAM,
                          __global Counters* restrict counters) {
#if TIDE_PS_HAS(NEE)
    Vec3 org = vec3(ps_sh_org_x[slot], ps_sh_org_y[slot], ps_sh_org_z[slot]);
    Vec3 dir = vec3(ps_sh_dir_x[slot], ps_sh_dir_y[slot], ps_sh_dir_z[slot]);
    Hit h = bvh_trace(nodes, tris, prim_info TIDE_INSTANCE_ARG, org, dir, RL(1.0), 1);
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
#endif
#endif
