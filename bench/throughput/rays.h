// Ray batches of the throughput bench, made once per scene and shared by every tracer:
//  - primary: camera rays through a jittered point of each pixel, in 8 x 8 pixel tiles;
//  - diffuse: from the primary hits, in pixel order, cosine-distributed about the geometric
//    normal on the side the camera ray came from (the first bounce of a Lambert path);
//  - shadow: from the same hit points to a uniform point on an emissive triangle, as the
//    shade kernels make them (unnormalized direction, tmax 1, both ends offset off their
//    surfaces).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "bvh/bvh.h"
#include "scene/scene.h"

namespace tide::bench {
struct RayBatch {
    std::string name;      // "primary", "diffuse", "shadow"
    bool any_hit = false;  // shadow rays: traced by connect (any hit), the others by extend
    bool camera = false;   // camera rays: extend takes tmax from the path state (depth 0)
    std::vector<float> ox, oy, oz, dx, dy, dz, tmax;
    size_t size() const { return ox.size(); }
    void push(Vec3 o, Vec3 d, float t);
};

// Three batches of `rays` rays each (primary, diffuse, shadow), from fixed seeds. The primary
// rays are traced here once (natively, on `threads` threads) to place the others; rows of
// primary hits repeat with new random numbers until a batch is full. Throws tide::Error when
// no camera ray hits anything or the scene has no emissive triangle.
std::vector<RayBatch> make_ray_batches(const Scene& scene, const Bvh& bvh, size_t rays,
                                       int threads);
}  // namespace tide::bench
