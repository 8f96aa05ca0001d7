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

// Instances (TIDE_INSTANCES; docs/architecture.md, "Instances"): a group's primitives are
// stored once, in group space, under their own tree; an instance is a record of the top-level
// tree that places the group in the world. Its rows are 3 x 4 affine transforms, row-major
// (the linear part, then the translation in the fourth column).
typedef struct {
    float to_group[12];  // world -> group space
    float to_world[12];  // group -> world space
    uint root;           // the root node of the group's tree
    uint pad[3];
} Instance;
#define TIDE_NO_INSTANCE 0xffffffffu
// The instance table as the last geometry parameter and argument of the traversal's callers.
#ifdef TIDE_INSTANCES
#define TIDE_INSTANCE_PARAM , TIDE_GLOBAL const Instance* instances
#define TIDE_INSTANCE_ARG , instances
#else
#define TIDE_INSTANCE_PARAM
#define TIDE_INSTANCE_ARG
#endif

// Closest hit with t in (0, tmax). any_hit != 0 stops at the first hit found (shadow rays).
// With instances, prim is the group's primitive and inst the instance whose ray hit it (the hit's
// t is the same along the instance's ray, which is not renormalized).
typedef struct {
    real t, b1, b2;
    uint prim;  // index in leaf order, TIDE_NO_HIT for a miss
#ifdef TIDE_INSTANCES
    uint inst;  // TIDE_NO_INSTANCE for a primitive of the top-level tree
#endif
#ifdef TIDE_COUNTERS
    uint node_visits, tri_tests;  // nodes fetched (W box tests each), primitives tested
#endif
} Hit;
#define TIDE_NO_HIT 0xffffffffu

// The point, direction and normal transforms of a 3 x 4 row-major matrix m. A normal goes
// through the inverse transpose: xform_normal takes the inverse (the other matrix of the pair).
TIDE_FN Vec3 xform_vector(TIDE_GLOBAL const float* m, Vec3 v) {
    return vec3(m[0] * v.x + m[1] * v.y + m[2] * v.z, m[4] * v.x + m[5] * v.y + m[6] * v.z,
                m[8] * v.x + m[9] * v.y + m[10] * v.z);
}
TIDE_FN Vec3 xform_point(TIDE_GLOBAL const float* m, Vec3 p) {
    return v_add(xform_vector(m, p), vec3(m[3], m[7], m[11]));
}
TIDE_FN Vec3 xform_normal(TIDE_GLOBAL const float* inverse, Vec3 n) {
    const TIDE_GLOBAL float* m = inverse;
    return vec3(m[0] * n.x + m[4] * n.y + m[8] * n.z, m[1] * n.x + m[5] * n.y + m[9] * n.z,
                m[2] * n.x + m[6] * n.y + m[10] * n.z);
}

// A tree of primitives only: the whole scene's, or with instances a group's.
#define TIDE_TREE_FN trace_tree
#define TIDE_TREE_INSTANCE_PARAMS
#include "bvh_tree.inc"
#undef TIDE_TREE_FN
#undef TIDE_TREE_INSTANCE_PARAMS

#ifdef TIDE_INSTANCES
// The ray of instance `index` in its group's space, traced through the group's tree; on a
// closer hit, the hit records the instance.
TIDE_FN int trace_instance(TIDE_GLOBAL const BvhNode* nodes, TIDE_GLOBAL const Triangle* tris,
                           TIDE_GLOBAL const uint* prim_info, TIDE_GLOBAL const Instance* instances,
                           uint index, Vec3 org, Vec3 dir, Hit* best, int any_hit) {
    TIDE_GLOBAL const Instance* in = instances + index;
    Vec3 o = xform_point(in->to_group, org), d = xform_vector(in->to_group, dir);
    if (!trace_tree(nodes, tris, prim_info, in->root, o, d, best, any_hit)) return 0;
    best->inst = index;
    return 1;
}
// The top-level tree, whose leaves may hold instances.
#define TIDE_TREE_FN trace_top
#define TIDE_TREE_INSTANCES
#define TIDE_TREE_INSTANCE_PARAMS TIDE_INSTANCE_PARAM
#include "bvh_tree.inc"
#undef TIDE_TREE_FN
#undef TIDE_TREE_INSTANCES
#undef TIDE_TREE_INSTANCE_PARAMS
#endif

// Closest hit with t in (0, tmax) from the root (node 0); any_hit != 0 stops at the first hit
// found (shadow rays).
TIDE_FN Hit bvh_trace(TIDE_GLOBAL const BvhNode* nodes, TIDE_GLOBAL const Triangle* tris,
                      TIDE_GLOBAL const uint* prim_info TIDE_INSTANCE_PARAM, Vec3 org, Vec3 dir,
                      real tmax, int any_hit) {
    Hit best;
    best.t = tmax;
    best.b1 = RL(0.0);
    best.b2 = RL(0.0);
    best.prim = TIDE_NO_HIT;
    TIDE_COUNT(best.node_visits = 0u; best.tri_tests = 0u;)
#ifdef TIDE_INSTANCES
    best.inst = TIDE_NO_INSTANCE;
    trace_top(nodes, tris, prim_info, instances, 0u, org, dir, &best, any_hit);
#else
    trace_tree(nodes, tris, prim_info, 0u, org, dir, &best, any_hit);
#endif
    return best;
}
#endif
