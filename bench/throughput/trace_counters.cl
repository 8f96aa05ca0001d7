// trace_counters (throughput bench only): the traversal of extend (closest hit) or connect
// (any hit) on the same path-state columns, built with -DTIDE_COUNTERS so bvh_trace counts
// its work. Inputs: slots [0, n) of the path state. Outputs per slot: nodes fetched and
// primitives tested.
#include "shared/bvh.h"
#include "shared/path_state.h"

__kernel void trace_counters(TIDE_PS_PARAMS uint n, int any_hit,
                             __global const BvhNode* restrict nodes,
                             __global const Triangle* restrict tris,
                             __global const uint* restrict prim_info,
                             __global uint* restrict node_visits,
                             __global uint* restrict tri_tests) {
    uint slot = get_global_id(0);
    if (slot >= n) return;
    Vec3 org, dir;
    float tmax;
    if (any_hit) {  // as connect.cl
        org = vec3(ps_sh_org_x[slot], ps_sh_org_y[slot], ps_sh_org_z[slot]);
        dir = vec3(ps_sh_dir_x[slot], ps_sh_dir_y[slot], ps_sh_dir_z[slot]);
        tmax = 1.0f;
    } else {  // as extend.cl
        org = vec3(ps_org_x[slot], ps_org_y[slot], ps_org_z[slot]);
        dir = vec3(ps_dir_x[slot], ps_dir_y[slot], ps_dir_z[slot]);
        tmax = ps_depth[slot] == 0u ? ps_tmax[slot] : TIDE_INF;
    }
    Hit h = bvh_trace(nodes, tris, prim_info, org, dir, tmax, any_hit);
    node_visits[slot] = h.node_visits;
    tri_tests[slot] = h.tri_tests;
}
