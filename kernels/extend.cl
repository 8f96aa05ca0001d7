// extend: closest hit for every ray in the current extension queue.
// Inputs: queue[0, n) of slots; their org/dir. Outputs: hit_t/hit_prim/hit_b1/hit_b2 per slot.
#include "shared/bvh.h"
#include "shared/path_state.h"

__kernel void extend(TIDE_PS_PARAMS __global const uint* restrict queue, uint n,
                     __global const BvhNode* restrict nodes,
                     __global const Triangle* restrict tris) {
    uint i = get_global_id(0);
    if (i >= n) return;
    uint slot = queue[i];
    Vec3 org = vec3(ps_org_x[slot], ps_org_y[slot], ps_org_z[slot]);
    Vec3 dir = vec3(ps_dir_x[slot], ps_dir_y[slot], ps_dir_z[slot]);
    Hit h = bvh_trace(nodes, tris, org, dir, TIDE_INF, 0);
    ps_hit_t[slot] = h.t;
    ps_hit_prim[slot] = h.prim;
    ps_hit_b1[slot] = h.b1;
    ps_hit_b2[slot] = h.b2;
}
