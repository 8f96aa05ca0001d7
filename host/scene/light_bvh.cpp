#include "scene/light_bvh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <glm/gtc/constants.hpp>

#include "kernels/shared/light_bvh.h"

namespace tide {
namespace {
struct Cone {
    glm::vec3 axis{0.0f, 0.0f, 1.0f};
    float cos_o = 1.0f;
    bool empty = true;
};

float angle_between(glm::vec3 a, glm::vec3 b) {
    return std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f));
}

// The smallest cone found by the construction of pbrt-v4's DirectionCone::Union.
Cone cone_union(const Cone& a, const Cone& b) {
    if (a.empty) return b;
    if (b.empty) return a;
    const float pi = glm::pi<float>();
    float ta = std::acos(std::clamp(a.cos_o, -1.0f, 1.0f));
    float tb = std::acos(std::clamp(b.cos_o, -1.0f, 1.0f));
    float td = angle_between(a.axis, b.axis);
    if (std::min(td + tb, pi) <= ta) return a;
    if (std::min(td + ta, pi) <= tb) return b;
    float to = 0.5f * (ta + td + tb);
    Cone all;
    all.empty = false;
    all.cos_o = -1.0f;
    if (to >= pi) return all;
    glm::vec3 wr = glm::cross(a.axis, b.axis);
    if (glm::dot(wr, wr) < 1e-12f) {  // (anti)parallel axes: no rotation axis to turn about
        if (glm::dot(a.axis, b.axis) < 0.0f) return all;
        Cone c = a;
        c.cos_o = std::cos(std::min(pi, std::max(ta, tb) + td));
        return c;
    }
    wr = glm::normalize(wr);
    float tr = to - ta;  // rotate a's axis towards b's (Rodrigues)
    glm::vec3 v = a.axis;
    glm::vec3 w = v * std::cos(tr) + glm::cross(wr, v) * std::sin(tr) +
                  wr * glm::dot(wr, v) * (1.0f - std::cos(tr));
    Cone c;
    c.empty = false;
    c.axis = glm::normalize(w);
    c.cos_o = std::cos(to);
    return c;
}

struct Builder {
    std::vector<LightBounds> items;
    struct Node {
        glm::vec3 lo, hi, axis;
        float cos_o, power;
        uint32_t child;
        bool leaf;
    };
    std::vector<Node> nodes;
    std::vector<uint32_t> trail;
    int depth = 0;

    uint32_t build(size_t first, size_t count, uint32_t bits, int level) {
        if (level > TIDE_LBVH_MAX_DEPTH) throw std::runtime_error("light BVH too deep");
        depth = std::max(depth, level);
        Node n;
        n.lo = glm::vec3(INFINITY);
        n.hi = glm::vec3(-INFINITY);
        Cone cone;
        n.power = 0.0f;
        glm::vec3 clo(INFINITY), chi(-INFINITY);
        for (size_t i = first; i < first + count; ++i) {
            const LightBounds& l = items[i];
            n.lo = glm::min(n.lo, l.lo);
            n.hi = glm::max(n.hi, l.hi);
            Cone c;
            c.empty = false;
            c.axis = l.axis;
            c.cos_o = l.cos_o;
            cone = cone_union(cone, c);
            n.power += l.power;
            glm::vec3 centre = 0.5f * (l.lo + l.hi);
            clo = glm::min(clo, centre);
            chi = glm::max(chi, centre);
        }
        n.axis = cone.axis;
        n.cos_o = cone.cos_o;
        uint32_t id = static_cast<uint32_t>(nodes.size());
        nodes.push_back(n);
        if (count == 1) {
            nodes[id].leaf = true;
            nodes[id].child = items[first].row;
            trail[items[first].row] = bits;
            return id;
        }
        // Median split along the widest axis of the centres.
        glm::vec3 ext = chi - clo;
        int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
        size_t mid = first + count / 2;
        std::nth_element(items.begin() + first, items.begin() + mid, items.begin() + first + count,
                         [axis](const LightBounds& a, const LightBounds& b) {
                             return a.lo[axis] + a.hi[axis] < b.lo[axis] + b.hi[axis];
                         });
        build(first, mid - first, bits, level + 1);  // the left child is node id + 1
        uint32_t right = build(mid, first + count - mid, bits | (1u << level), level + 1);
        nodes[id].leaf = false;
        nodes[id].child = right;
        return id;
    }
};
}  // namespace

LightBvh build_light_bvh(const std::vector<LightBounds>& lights, uint32_t row_count) {
    LightBvh out;
    if (lights.empty()) return out;
    Builder b;
    b.items = lights;
    b.trail.assign(row_count, 0u);
    b.build(0, lights.size(), 0u, 0);
    uint32_t nc = static_cast<uint32_t>(b.nodes.size());
    out.node_count = nc;
    out.nodes.assign(TIDE_LBVH_FIELDS * nc, 0.0f);
    for (uint32_t k = 0; k < nc; ++k) {
        const Builder::Node& n = b.nodes[k];
        for (uint32_t c = 0; c < 3; ++c) {
            TIDE_SOA(out.nodes, nc, TIDE_LBVH_LO + c, k) = n.lo[c];
            TIDE_SOA(out.nodes, nc, TIDE_LBVH_HI + c, k) = n.hi[c];
            TIDE_SOA(out.nodes, nc, TIDE_LBVH_AXIS + c, k) = n.axis[c];
        }
        TIDE_SOA(out.nodes, nc, TIDE_LBVH_COS_O, k) = n.cos_o;
        TIDE_SOA(out.nodes, nc, TIDE_LBVH_POWER, k) = n.power;
        TIDE_SOA(out.nodes, nc, TIDE_LBVH_CHILD, k) = static_cast<float>(n.child);
        TIDE_SOA(out.nodes, nc, TIDE_LBVH_LEAF, k) = n.leaf ? 1.0f : 0.0f;
        if (n.child >= (1u << 24)) throw std::runtime_error("light BVH: more than 2^24 nodes");
    }
    out.trail = b.trail;
    out.depth = b.depth;
    return out;
}
}  // namespace tide
