// Binned-SAH BVH builder (Wald 2007, "On fast Construction of SAH-based Bounding Volume
// Hierarchies"): a binary tree, collapsed to the wide device layout of kernels/shared/bvh.h.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "kernels/shared/bvh.h"

namespace tide {
struct BvhOptions {
    int bins = 16;                       // SAH bins per axis
    int max_leaf = 8;                    // a node with more triangles is always split
    float trav_cost = 1.0f;              // cost of one node visit relative to one triangle test
    int max_depth = TIDE_BVH_MAX_DEPTH;  // deeper binary nodes split at the median
};

struct Bvh {
    std::vector<BvhNode> nodes;       // nodes[0] is the root
    std::vector<Triangle> tris;       // triangles in leaf order
    std::vector<uint32_t> order;      // order[leaf index] = index of the input triangle
    int depth = 1;                    // wide nodes on the longest root-to-leaf path
    int binary_depth = 0;             // deepest leaf of the binary tree it was collapsed from
    int stack = 1;                    // traversal stack entries this tree needs (-DTIDE_BVH_STACK)
    std::vector<Instance> instances;  // two-level trees only (build_two_level)
};

// Box of a primitive that is not a triangle (an analytic sphere stored in a Triangle record);
// an empty box (lo > hi) means "the triangle's own bounds".
struct PrimBounds {
    glm::vec3 lo{1.0f}, hi{0.0f};
};

// Builds over `tris` (primitive records in input order); `bounds`, when given, holds one
// PrimBounds per record.
Bvh build_bvh(const std::vector<Triangle>& tris, const BvhOptions& options = {},
              const std::vector<PrimBounds>* bounds = nullptr);

// The box of a tree: the union of its root's child boxes (empty slots are inside out).
PrimBounds tree_bounds(const Bvh& t);

// A two-level BVH (kernels/shared/bvh.h, Instance): each group's records (`group_of[i]`, kNoGroup
// for the world's) under a tree of their own, and a top-level tree over the world's records and
// one record per instance (group, to_world). One Bvh: the top-level tree first (root 0), then
// the groups' trees; `order` maps each leaf record to its input record, an instance's to
// tris.size() + its index; `instances` holds the device table; `stack` covers the deepest pair.
constexpr uint32_t kNoGroup = 0xffffffffu;
struct BvhInstance {
    uint32_t group = 0;
    glm::mat4 to_world{1.0f};
};
Bvh build_two_level(const std::vector<Triangle>& tris, const std::vector<PrimBounds>* bounds,
                    const std::vector<uint32_t>& group_of, uint32_t groups,
                    const std::vector<BvhInstance>& instances, const BvhOptions& options = {});
}  // namespace tide
