// The device BVH: a binary tree whose nodes hold both children's boxes (Aila and Laine 2009), so
// one node fetch tests two boxes. Built and flattened on the host (host/bvh/), traversed here by
// the extend (closest hit) and connect (any hit) kernels and by the C++ tests.
#ifndef TIDE_SHARED_BVH_H
#define TIDE_SHARED_BVH_H
#include "geometry.h"
#include "scene_types.h"
#include "sphere.h"

// 64 bytes. A child with count == 0 is an inner node: `index` is its node index. A child with
// count > 0 is a leaf: triangles [index, index + count) in leaf order. A tree that is one leaf
// has that leaf as both children of its root node.
typedef struct {
    float l_min_x, l_min_y, l_min_z;
    uint l_index;
    float l_max_x, l_max_y, l_max_z;
    uint l_count;
    float r_min_x, r_min_y, r_min_z;
    uint r_index;
    float r_max_x, r_max_y, r_max_z;
    uint r_count;
} BvhNode;

#define TIDE_BVH_STACK 64

// Per-ray constants of the slab test. Zero direction components become tiny ones with the same
// sign, so (bound - org) * inv never forms 0 * inf.
typedef struct {
    Vec3 org, inv;
} SlabRay;

TIDE_FN real safe_inverse(real d) {
    return RL(1.0) / (fabs(d) > RL(1e-30) ? d : copysign(RL(1e-30), d));
}
TIDE_FN SlabRay slab_setup(Vec3 org, Vec3 dir) {
    SlabRay s;
    s.org = org;
    s.inv = vec3(safe_inverse(dir.x), safe_inverse(dir.y), safe_inverse(dir.z));
    return s;
}

// Entry distance of the ray into the box, or TIDE_INF for a miss within (0, tmax). The far
// distance is scaled by 1 + 2 gamma(3) (Ize 2013) so rounding never culls a box the ray touches.
TIDE_FN real slab_entry(SlabRay s, real mnx, real mny, real mnz, real mxx, real mxy, real mxz,
                        real tmax) {
    real tx0 = (mnx - s.org.x) * s.inv.x, tx1 = (mxx - s.org.x) * s.inv.x;
    real ty0 = (mny - s.org.y) * s.inv.y, ty1 = (mxy - s.org.y) * s.inv.y;
    real tz0 = (mnz - s.org.z) * s.inv.z, tz1 = (mxz - s.org.z) * s.inv.z;
    real tn = fmax(fmax(fmin(tx0, tx1), fmin(ty0, ty1)), fmax(fmin(tz0, tz1), RL(0.0)));
    real tf = fmin(fmin(fmax(tx0, tx1), fmax(ty0, ty1)), fmin(fmax(tz0, tz1), tmax));
    return tn <= tf * RL(1.0000004) ? tn : TIDE_INF;
}

// TIDE_COUNTERS (defined only by the throughput bench, bench/throughput/) counts the work of
// each trace in the Hit; normal builds compile none of it.
#ifdef TIDE_COUNTERS
#define TIDE_COUNT(statement) statement
#else
#define TIDE_COUNT(statement)
#endif

typedef struct {
    real t, b1, b2;
    uint prim;  // index in leaf order, TIDE_NO_HIT for a miss
#ifdef TIDE_COUNTERS
    uint node_visits, tri_tests;  // nodes fetched (two box tests each), primitives tested
#endif
} Hit;
#define TIDE_NO_HIT 0xffffffffu

// Closest hit with t in (0, tmax). any_hit != 0 stops at the first hit found (shadow rays).
// prim_info (scene_types.h) is read only in builds with TIDE_SPHERES, to tell spheres apart.
TIDE_FN Hit bvh_trace(TIDE_GLOBAL const BvhNode* nodes, TIDE_GLOBAL const Triangle* tris,
                      TIDE_GLOBAL const uint* prim_info, Vec3 org, Vec3 dir, real tmax,
                      int any_hit) {
#ifndef TIDE_SPHERES
    (void)prim_info;
#endif
    Hit best;
    best.t = tmax;
    best.b1 = RL(0.0);
    best.b2 = RL(0.0);
    best.prim = TIDE_NO_HIT;
    TIDE_COUNT(best.node_visits = 0u; best.tri_tests = 0u;)
    WatertightRay wr = watertight_setup(org, dir);
    SlabRay sr = slab_setup(org, dir);
    uint stack[TIDE_BVH_STACK];
    int sp = 0;
    uint node = 0;
    for (;;) {
        BvhNode nd = nodes[node];
        TIDE_COUNT(best.node_visits++;)
        real tl = slab_entry(sr, nd.l_min_x, nd.l_min_y, nd.l_min_z, nd.l_max_x, nd.l_max_y,
                             nd.l_max_z, best.t);
        real tr = slab_entry(sr, nd.r_min_x, nd.r_min_y, nd.r_min_z, nd.r_max_x, nd.r_max_y,
                             nd.r_max_z, best.t);
        // Leaves are intersected at once; inner children are visited nearest first.
        uint next[2];
        int n_next = 0;
        for (int side = 0; side < 2; ++side) {
            real te = side == 0 ? tl : tr;
            uint index = side == 0 ? nd.l_index : nd.r_index;
            uint count = side == 0 ? nd.l_count : nd.r_count;
            if (te == TIDE_INF) continue;
            if (count == 0) {
                next[n_next++] = index;
                continue;
            }
            for (uint i = index; i < index + count; ++i) {
                TriHit h;
                TIDE_COUNT(best.tri_tests++;)
#ifdef TIDE_SPHERES
                if ((prim_info[i] & TIDE_PRIM_SPHERE) != 0u) {
                    h.t = sphere_intersect(sphere_center(tris[i]), tris[i].v1x, org, dir, best.t);
                    h.b1 = RL(0.0);
                    h.b2 = RL(0.0);
                } else
#endif
                    h = watertight_intersect(wr, tris[i], best.t);
                if (h.t > RL(0.0)) {
                    best.t = h.t;
                    best.b1 = h.b1;
                    best.b2 = h.b2;
                    best.prim = i;
                    if (any_hit) return best;
                }
            }
        }
        if (n_next == 2) {
            int left_first = tl <= tr;
            uint near_child = left_first ? next[0] : next[1];
            uint far_child = left_first ? next[1] : next[0];
            if (sp < TIDE_BVH_STACK) stack[sp++] = far_child;
            node = near_child;
        } else if (n_next == 1) {
            node = next[0];
        } else {
            if (sp == 0) break;
            node = stack[--sp];
        }
    }
    return best;
}
#endif
