// The native baseline: the BVH of host/bvh/ traversed by kernels/shared/bvh.h's bvh_trace
// compiled as C++ (-O3 -march=native), the same algorithm as the extend and connect kernels,
// on a fixed number of std::threads.
#pragma once
#include <cstdint>
#include <vector>

#include "bvh/bvh.h"
#include "throughput/rays.h"

namespace tide::bench {
// What a tracer found for each ray of a batch. Closest hit: t and the primitive (leaf order,
// TIDE_NO_HIT for a miss). Any hit: prim 0 for occluded, TIDE_NO_HIT for unoccluded.
struct Hits {
    std::vector<float> t;
    std::vector<uint32_t> prim;
    // Closest hit: the hit point and unit geometric normal, as extend writes them.
    std::vector<float> px, py, pz, nx, ny, nz;
    void resize(size_t n);
};

class NativeTracer {
  public:
    NativeTracer(const Bvh& bvh, const std::vector<uint32_t>& prim_info, int threads);
    // Rays [0, batch.size()) into `out` (resized to fit).
    void trace(const RayBatch& batch, Hits& out) const;

  private:
    const Bvh& bvh_;
    const std::vector<uint32_t>& prim_info_;
    int threads_;
};
}  // namespace tide::bench
