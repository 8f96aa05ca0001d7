// extend: closest hit for every ray in the current extension queue.
// Inputs: queue[0, n) of slots; their org/dir. Outputs per slot: hit_t, hit_prim, and for hits
// the point and the unit geometric normal. Traversal never vectorizes across work-items, so
// the triangle's geometry is read here, keeping the shade kernels free of vertex loads.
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
    // Camera rays end at the far clip plane (ps_tmax, written by generate); later rays do not.
    float tmax = ps_depth[slot] == 0u ? ps_tmax[slot] : TIDE_INF;
    Hit h = bvh_trace(nodes, tris, org, dir, tmax, 0);
    ps_hit_t[slot] = h.t;
    ps_hit_prim[slot] = h.prim;
    // Misses get defined values too: shade computes on every lane and masks the results.
    Vec3 p = org, ng = vec3(0.0f, 0.0f, 1.0f);
    if (h.prim != TIDE_NO_HIT) {
        Triangle tri = load_triangle(tris, h.prim);
        p = tri_point(tri, h.b1, h.b2);
        ng = v_normalize(tri_normal(tri));
    }
    ps_hit_px[slot] = p.x;
    ps_hit_py[slot] = p.y;
    ps_hit_pz[slot] = p.z;
    ps_hit_nx[slot] = ng.x;
    ps_hit_ny[slot] = ng.y;
    ps_hit_nz[slot] = ng.z;
}
