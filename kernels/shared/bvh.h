// The device BVH: a TIDE_BVH_WIDTH-wide tree (8 children per node) collapsed from the binary
// SAH tree of host/bvh/. A node holds its children's boxes as rows of W floats (structure of
// arrays), so one node fetch tests all W boxes with W-wide vector arithmetic inside one
// work-item (wide.h). Traversed here by the extend (closest hit) and connect (any hit) kernels,
// by the C++ tests and by the native bench baseline.
#ifndef TIDE_SHARED_BVH_H
#define TIDE_SHARED_BVH_H
#include "geometry.h"
#include "scene_types.h"
#include "sphere.h"
#include "wide.h"

// 256 bytes (W = 8). Child slot i: count[i] == 0 is an inner node (child[i] its node index) or
// an empty slot, count[i] > 0 a leaf (primitives [child[i], child[i] + count[i]) in leaf
// order). Rows of `bounds`: low x, y, z, then high x, y, z; an empty slot's box is low +inf,
// high -inf, which every ray misses.
typedef struct {
    float bounds[6][TIDE_BVH_WIDTH];
    uint child[TIDE_BVH_WIDTH];
    uint count[TIDE_BVH_WIDTH];
} BvhNode;

// Binary depth from which the builder splits at the median (BvhOptions::max_depth).
#define TIDE_BVH_MAX_DEPTH 60
// Traversal stack entries. The host passes the tree's own need (-DTIDE_BVH_STACK, Bvh::stack,
// rounded up); without it, room for W - 1 stacked children at each of TIDE_BVH_MAX_DEPTH
// levels, which no tree of the builder has come near (random soups of 1k-100k triangles need
// 22-36). build_bvh refuses a tree that needs more.
#ifndef TIDE_BVH_STACK
#define TIDE_BVH_STACK ((TIDE_BVH_WIDTH - 1) * TIDE_BVH_MAX_DEPTH + 1)
#endif

// Per-ray constants of the slab test. Zero direction components become tiny ones with the same
// sign, so (bound - org) * inv never forms 0 * inf. `near_*` is the row of the box side the
// ray enters each slab by (low where the direction is positive), `far_*` the other one.
typedef struct {
    wreal org_x, org_y, org_z, inv_x, inv_y, inv_z;
    int near_x, near_y, near_z, far_x, far_y, far_z;
} SlabRay;

TIDE_FN real safe_inverse(real d) {
    return RL(1.0) / (fabs(d) > RL(1e-30) ? d : copysign(RL(1e-30), d));
}
TIDE_FN SlabRay slab_setup(Vec3 org, Vec3 dir) {
    SlabRay s;
    real ix = safe_inverse(dir.x), iy = safe_inverse(dir.y), iz = safe_inverse(dir.z);
    s.org_x = wsplat(org.x);
    s.org_y = wsplat(org.y);
    s.org_z = wsplat(org.z);
    s.inv_x = wsplat(ix);
    s.inv_y = wsplat(iy);
    s.inv_z = wsplat(iz);
    s.near_x = ix >= RL(0.0) ? 0 : 3;
    s.near_y = iy >= RL(0.0) ? 1 : 4;
    s.near_z = iz >= RL(0.0) ? 2 : 5;
    s.far_x = 3 - s.near_x;
    s.far_y = 5 - s.near_y;
    s.far_z = 7 - s.near_z;
    return s;
}

// The far distance is scaled by 1 + 2 gamma(3) (Ize 2013) so rounding never culls a box the
// ray touches; a stacked child is dropped by the same margin.
#define TIDE_SLAB_MARGIN RL(1.0000004)

// Entry distances of the ray into the node's W boxes (`entry`), and bit i set where box i is
// entered within (0, tmax).
TIDE_FN uint slab_test(SlabRay s, TIDE_GLOBAL const BvhNode* node, real tmax, real* entry) {
    wreal tn = wmax(wmax((wload(node->bounds[s.near_x]) - s.org_x) * s.inv_x,
                         (wload(node->bounds[s.near_y]) - s.org_y) * s.inv_y),
                    wmax((wload(node->bounds[s.near_z]) - s.org_z) * s.inv_z, wsplat(RL(0.0))));
    wreal tf = wmin(wmin((wload(node->bounds[s.far_x]) - s.org_x) * s.inv_x,
                         (wload(node->bounds[s.far_y]) - s.org_y) * s.inv_y),
                    wmin((wload(node->bounds[s.far_z]) - s.org_z) * s.inv_z, wsplat(tmax)));
    wstore(tn, entry);
    return wbits(tn <= tf * TIDE_SLAB_MARGIN);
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
    uint node_visits, tri_tests;  // nodes fetched (W box tests each), primitives tested
#endif
} Hit;
#define TIDE_NO_HIT 0xffffffffu

// Closest hit with t in (0, tmax). any_hit != 0 stops at the first hit found (shadow rays).
// prim_info (scene_types.h) is read only in builds with TIDE_SPHERES, to tell spheres apart.
// Per node: leaves are intersected at once, inner children go on the stack nearest on top,
// and a stacked child whose entry lies beyond the closest hit found since is skipped.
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
    uint stack_node[TIDE_BVH_STACK];
    real stack_t[TIDE_BVH_STACK];
    int sp = 0;
    uint node = 0;
    for (;;) {
        TIDE_GLOBAL const BvhNode* nd = nodes + node;
        TIDE_COUNT(best.node_visits++;)
        real entry[TIDE_BVH_WIDTH];
        uint hits = slab_test(sr, nd, best.t, entry);
        const int base = sp;
        while (hits != 0u) {
            uint c = lowest_bit(hits);
            hits &= hits - 1u;
            uint index = nd->child[c], count = nd->count[c];
            if (count == 0u) {  // inner: insert into this node's run of the stack, by entry
                real te = entry[c];
                int j = sp++;
                for (; j > base && stack_t[j - 1] < te; --j) {
                    stack_t[j] = stack_t[j - 1];
                    stack_node[j] = stack_node[j - 1];
                }
                stack_t[j] = te;
                stack_node[j] = index;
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
        do {
            if (sp == 0) return best;
            --sp;
        } while (stack_t[sp] > best.t * TIDE_SLAB_MARGIN);
        node = stack_node[sp];
    }
}
#endif
