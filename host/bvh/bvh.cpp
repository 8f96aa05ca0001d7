#include "bvh/bvh.h"

#include <algorithm>
#include <glm/glm.hpp>
#include <limits>
#include <stdexcept>
#include <string>

namespace tide {
namespace {
struct Box {
    glm::vec3 lo{std::numeric_limits<float>::infinity()};
    glm::vec3 hi{-std::numeric_limits<float>::infinity()};
    void grow(const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    float area() const {
        glm::vec3 d = hi - lo;
        return d.x < 0.0f ? 0.0f : 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
    }
};

struct BuildNode {
    Box box;
    int left = -1, right = -1;  // children in `nodes`; -1 for a leaf
    uint32_t first = 0, count = 0;
};

class Builder {
  public:
    Builder(const std::vector<Triangle>& tris, const std::vector<PrimBounds>* bounds,
            const BvhOptions& o)
        : opt_(o) {
        for (size_t i = 0; i < tris.size(); ++i) {
            const Triangle& t = tris[i];
            Box b;
            if (bounds && (*bounds)[i].lo.x <= (*bounds)[i].hi.x) {
                b.grow((*bounds)[i].lo);
                b.grow((*bounds)[i].hi);
            } else {
                b.grow(glm::vec3(t.v0x, t.v0y, t.v0z));
                b.grow(glm::vec3(t.v1x, t.v1y, t.v1z));
                b.grow(glm::vec3(t.v2x, t.v2y, t.v2z));
            }
            boxes_.push_back(b);
            centroids_.push_back(0.5f * (b.lo + b.hi));
        }
        index_.resize(tris.size());
        for (size_t i = 0; i < tris.size(); ++i) index_[i] = static_cast<uint32_t>(i);
    }

    int build(uint32_t first, uint32_t count, int depth) {
        int id = static_cast<int>(nodes_.size());
        nodes_.emplace_back();
        Box box, cbox;
        for (uint32_t i = first; i < first + count; ++i) {
            box.grow(boxes_[index_[i]]);
            cbox.grow(centroids_[index_[i]]);
        }
        nodes_[id].box = box;
        max_depth_ = std::max(max_depth_, depth);
        uint32_t mid = split(first, count, box, cbox, depth);
        if (mid == first) {  // leaf
            nodes_[id].first = first;
            nodes_[id].count = count;
            return id;
        }
        int l = build(first, mid - first, depth + 1);
        int r = build(mid, first + count - mid, depth + 1);
        nodes_[id].left = l;
        nodes_[id].right = r;
        return id;
    }

    const std::vector<BuildNode>& nodes() const { return nodes_; }
    const std::vector<uint32_t>& index() const { return index_; }
    int max_depth() const { return max_depth_; }

  private:
    // Returns the first index of the right half, or `first` to make a leaf.
    uint32_t split(uint32_t first, uint32_t count, const Box& box, const Box& cbox, int depth) {
        if (count <= 1) return first;
        glm::vec3 ext = cbox.hi - cbox.lo;
        int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
        auto begin = index_.begin() + first, end = begin + count;
        if (ext[axis] <= 0.0f || depth >= opt_.max_depth) {
            // All centroids coincide (or the tree is too deep): split by index if too many.
            if (count <= static_cast<uint32_t>(opt_.max_leaf) && depth < opt_.max_depth)
                return first;
            std::nth_element(begin, begin + count / 2, end, [&](uint32_t a, uint32_t b) {
                return centroids_[a][axis] < centroids_[b][axis];
            });
            return first + count / 2;
        }
        const int nb = opt_.bins;
        float best_cost = std::numeric_limits<float>::infinity();
        int best_axis = -1, best_bin = 0;
        std::vector<Box> bin_box(nb);
        std::vector<uint32_t> bin_count(nb);
        std::vector<float> right_cost(nb);
        for (int a = 0; a < 3; ++a) {
            if (ext[a] <= 0.0f) continue;
            std::fill(bin_box.begin(), bin_box.end(), Box{});
            std::fill(bin_count.begin(), bin_count.end(), 0u);
            float scale = nb / ext[a];
            for (auto it = begin; it != end; ++it) {
                int b =
                    std::min(nb - 1, static_cast<int>((centroids_[*it][a] - cbox.lo[a]) * scale));
                bin_box[b].grow(boxes_[*it]);
                bin_count[b]++;
            }
            Box acc;
            uint32_t n = 0;
            for (int b = nb - 1; b > 0; --b) {  // right side of the plane before bin b
                acc.grow(bin_box[b]);
                n += bin_count[b];
                right_cost[b] = acc.area() * n;
            }
            acc = Box{};
            n = 0;
            for (int b = 1; b < nb; ++b) {
                acc.grow(bin_box[b - 1]);
                n += bin_count[b - 1];
                float cost = acc.area() * n + right_cost[b];
                if (n > 0 && n < count && cost < best_cost) {
                    best_cost = cost;
                    best_axis = a;
                    best_bin = b;
                }
            }
        }
        float leaf_cost = static_cast<float>(count);
        float split_cost = opt_.trav_cost + best_cost / std::max(box.area(), 1e-30f);
        if (best_axis < 0 ||
            (split_cost >= leaf_cost && count <= static_cast<uint32_t>(opt_.max_leaf)))
            return count <= static_cast<uint32_t>(opt_.max_leaf) ? first
                                                                 : median(first, count, axis);
        float scale = nb / ext[best_axis];
        auto pivot = std::partition(begin, end, [&](uint32_t t) {
            int b = std::min(
                nb - 1, static_cast<int>((centroids_[t][best_axis] - cbox.lo[best_axis]) * scale));
            return b < best_bin;
        });
        return first + static_cast<uint32_t>(pivot - begin);
    }

    uint32_t median(uint32_t first, uint32_t count, int axis) {
        auto begin = index_.begin() + first;
        std::nth_element(begin, begin + count / 2, begin + count, [&](uint32_t a, uint32_t b) {
            return centroids_[a][axis] < centroids_[b][axis];
        });
        return first + count / 2;
    }

    BvhOptions opt_;
    std::vector<Box> boxes_;
    std::vector<glm::vec3> centroids_;
    std::vector<uint32_t> index_;
    std::vector<BuildNode> nodes_;
    int max_depth_ = 0;
};

// Collapses the binary tree into W-wide nodes (the device layout, kernels/shared/bvh.h): each
// wide node starts from a binary inner node's two children and repeatedly opens the inner
// child of largest surface area, until it has W children or only leaves (Wald et al. 2008,
// "Getting Rid of Packets").
class Collapser {
  public:
    Collapser(const std::vector<BuildNode>& bn, std::vector<BvhNode>& out) : bn_(bn), out_(out) {}

    // Emits the wide node for binary node `b`, depth first; returns {node index, the stack
    // entries traversing its subtree needs, its depth}.
    struct Result {
        uint32_t index;
        int stack, depth;
    };
    Result emit(int b) {
        std::vector<int> kids;
        if (bn_[b].left < 0)
            kids.push_back(b);  // the root is a leaf: a node with that one leaf
        else
            kids = {bn_[b].left, bn_[b].right};
        for (;;) {
            int open = -1;
            float open_area = -1.0f;
            for (size_t i = 0; i < kids.size(); ++i)
                if (bn_[kids[i]].left >= 0 && bn_[kids[i]].box.area() > open_area) {
                    open = static_cast<int>(i);
                    open_area = bn_[kids[i]].box.area();
                }
            if (open < 0 || kids.size() == TIDE_BVH_WIDTH) break;
            int k = kids[open];
            kids[open] = bn_[k].left;
            kids.push_back(bn_[k].right);
        }
        uint32_t id = static_cast<uint32_t>(out_.size());
        out_.emplace_back();
        BvhNode n{};
        for (int i = 0; i < TIDE_BVH_WIDTH; ++i) {
            for (int a = 0; a < 3; ++a) {
                n.bounds[a][i] = std::numeric_limits<float>::infinity();
                n.bounds[3 + a][i] = -std::numeric_limits<float>::infinity();
            }
        }
        int inner = 0, child_stack = 0, child_depth = 0;
        for (size_t i = 0; i < kids.size(); ++i) {
            const BuildNode& c = bn_[kids[i]];
            for (int a = 0; a < 3; ++a) {
                n.bounds[a][i] = c.box.lo[a];
                n.bounds[3 + a][i] = c.box.hi[a];
            }
            if (c.left < 0) {
                n.child[i] = c.first;
                n.count[i] = c.count;
                continue;
            }
            Result r = emit(kids[i]);
            n.child[i] = r.index;
            n.count[i] = 0;
            ++inner;
            child_stack = std::max(child_stack, r.stack);
            child_depth = std::max(child_depth, r.depth);
        }
        out_[id] = n;
        // All inner children are pushed, then the nearest popped and descended into with the
        // others still stacked.
        int stack = inner == 0 ? 0 : std::max(inner, inner - 1 + child_stack);
        return {id, stack, child_depth + 1};
    }

  private:
    const std::vector<BuildNode>& bn_;
    std::vector<BvhNode>& out_;
};
}  // namespace

Bvh build_bvh(const std::vector<Triangle>& tris, const BvhOptions& options,
              const std::vector<PrimBounds>* bounds) {
    Bvh out;
    if (tris.empty()) throw std::invalid_argument("build_bvh: no triangles");
    if (bounds && bounds->size() != tris.size())
        throw std::invalid_argument("build_bvh: one bounds entry per primitive expected");
    Builder b(tris, bounds, options);
    b.build(0, static_cast<uint32_t>(tris.size()), 0);
    out.binary_depth = b.max_depth();
    out.order = b.index();
    for (uint32_t i : out.order) out.tris.push_back(tris[i]);
    Collapser::Result root = Collapser(b.nodes(), out.nodes).emit(0);
    out.depth = root.depth;
    out.stack = std::max(root.stack, 1);
    if (out.stack > TIDE_BVH_STACK)
        throw std::runtime_error("BVH: the tree needs " + std::to_string(out.stack) +
                                 " traversal stack entries, more than the kernels' bound of " +
                                 std::to_string(TIDE_BVH_STACK));
    return out;
}

namespace {
// The box around the eight corners of b placed by m.
PrimBounds placed_bounds(const PrimBounds& b, const glm::mat4& m) {
    PrimBounds out{glm::vec3(std::numeric_limits<float>::infinity()),
                   glm::vec3(-std::numeric_limits<float>::infinity())};
    for (int c = 0; c < 8; ++c) {
        glm::vec3 p(c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z);
        glm::vec3 q = glm::vec3(m * glm::vec4(p, 1.0f));
        out.lo = glm::min(out.lo, q);
        out.hi = glm::max(out.hi, q);
    }
    // Rounding in the corners' transform must not cut the instance's rays: widen by a few ulps.
    glm::vec3 pad =
        4.0f * std::numeric_limits<float>::epsilon() * glm::max(glm::abs(out.lo), glm::abs(out.hi));
    out.lo -= pad;
    out.hi += pad;
    return out;
}

// m's first three rows as the kernels' 3 x 4 row-major matrix.
void put_rows(const glm::dmat4& m, float* rows) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) rows[4 * r + c] = static_cast<float>(m[c][r]);
}

// Appends tree t (its nodes and leaf records) to out, each index moved past out's.
void append_tree(const Bvh& t, Bvh& out) {
    const uint32_t node0 = static_cast<uint32_t>(out.nodes.size()),
                   prim0 = static_cast<uint32_t>(out.tris.size());
    for (BvhNode n : t.nodes) {
        for (int i = 0; i < TIDE_BVH_WIDTH; ++i) n.child[i] += n.count[i] > 0 ? prim0 : node0;
        out.nodes.push_back(n);
    }
    out.tris.insert(out.tris.end(), t.tris.begin(), t.tris.end());
    out.order.insert(out.order.end(), t.order.begin(), t.order.end());
}
}  // namespace

PrimBounds tree_bounds(const Bvh& t) {
    PrimBounds b{glm::vec3(std::numeric_limits<float>::infinity()),
                 glm::vec3(-std::numeric_limits<float>::infinity())};
    for (int i = 0; i < TIDE_BVH_WIDTH; ++i)
        for (int a = 0; a < 3; ++a) {
            b.lo[a] = std::min(b.lo[a], t.nodes[0].bounds[a][i]);
            b.hi[a] = std::max(b.hi[a], t.nodes[0].bounds[3 + a][i]);
        }
    return b;
}

Bvh build_two_level(const std::vector<Triangle>& tris, const std::vector<PrimBounds>* bounds,
                    const std::vector<uint32_t>& group_of, uint32_t groups,
                    const std::vector<BvhInstance>& instances, const BvhOptions& options) {
    if (group_of.size() != tris.size())
        throw std::invalid_argument("build_two_level: one group entry per primitive expected");
    if (bounds && bounds->size() != tris.size())
        throw std::invalid_argument("build_two_level: one bounds entry per primitive expected");
    std::vector<std::vector<uint32_t>> members(groups + 1);  // the world's last
    for (uint32_t i = 0; i < tris.size(); ++i) {
        uint32_t g = group_of[i] == kNoGroup ? groups : group_of[i];
        if (g > groups) throw std::invalid_argument("build_two_level: group index out of range");
        members[g].push_back(i);
    }
    auto subset = [&](const std::vector<uint32_t>& idx, std::vector<Triangle>& t,
                      std::vector<PrimBounds>& b) {
        for (uint32_t i : idx) {
            t.push_back(tris[i]);
            b.push_back(bounds ? (*bounds)[i] : PrimBounds{});
        }
    };
    std::vector<Bvh> trees(groups);
    for (uint32_t g = 0; g < groups; ++g) {
        if (members[g].empty()) throw std::invalid_argument("build_two_level: an empty group");
        std::vector<Triangle> t;
        std::vector<PrimBounds> b;
        subset(members[g], t, b);
        trees[g] = build_bvh(t, options, &b);
        for (uint32_t& o : trees[g].order) o = members[g][o];
    }
    // The top level: the world's records, then one per instance, boxed by its placed group.
    std::vector<Triangle> top_tris;
    std::vector<PrimBounds> top_bounds;
    subset(members[groups], top_tris, top_bounds);
    for (const BvhInstance& in : instances) {
        if (in.group >= groups)
            throw std::invalid_argument("build_two_level: instance of a missing group");
        top_tris.push_back(Triangle{});
        top_bounds.push_back(placed_bounds(tree_bounds(trees[in.group]), in.to_world));
    }
    Bvh out = build_bvh(top_tris, options, &top_bounds);
    const uint32_t world = static_cast<uint32_t>(members[groups].size()),
                   n = static_cast<uint32_t>(tris.size());
    for (uint32_t& o : out.order) o = o < world ? members[groups][o] : n + (o - world);
    std::vector<uint32_t> root(groups);
    int deepest = 0, deepest_binary = 0;
    for (uint32_t g = 0; g < groups; ++g) {
        root[g] = static_cast<uint32_t>(out.nodes.size());
        append_tree(trees[g], out);
        out.stack = std::max(out.stack, trees[g].stack);  // each level has a stack of its own
        deepest = std::max(deepest, trees[g].depth);
        deepest_binary = std::max(deepest_binary, trees[g].binary_depth);
    }
    out.depth += deepest;
    out.binary_depth += deepest_binary;
    for (const BvhInstance& in : instances) {
        Instance rec{};
        glm::dmat4 to_world(in.to_world);
        put_rows(to_world, rec.to_world);
        put_rows(glm::inverse(to_world), rec.to_group);
        rec.root = root[in.group];
        out.instances.push_back(rec);
    }
    return out;
}
}  // namespace tide
