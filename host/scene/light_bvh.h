// Light BVH for picking among many lights by potential contribution (Conty Estevez and Kulla
// 2018, "Importance Sampling of Many Lights with Adaptive Tree Splitting"): a binary tree over
// the finite lights (emissive triangles and spheres, point lights), each node bounding its
// lights' positions (a box), their emitting directions (a cone of normals) and their power.
// The kernels descend it choosing a child by its importance at the shading point
// (kernels/shared/light_bvh.h), so the cost per shading point is logarithmic.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace tide {
// What the builder needs of one light.
struct LightBounds {
    glm::vec3 lo, hi;    // box of its points
    glm::vec3 axis;      // unit axis of the cone of its normals
    float cos_o = 1.0f;  // cosine of that cone's half-angle (-1: every direction)
    float power = 0.0f;  // > 0
    uint32_t row = 0;    // its light table row
};

struct LightBvh {
    std::vector<float> nodes;  // TIDE_LBVH_FIELDS x node count, field-major
    uint32_t node_count = 0;
    std::vector<uint32_t> trail;  // per light row: child choices from the root (bit d: depth d)
    int depth = 0;
};

// Rows of lights absent from `lights` get trail 0 and are never reached (the environment).
LightBvh build_light_bvh(const std::vector<LightBounds>& lights, uint32_t row_count);
}  // namespace tide
