// The Embree 3 baseline: the bench scene's triangles (in BVH leaf order, so Embree's primID is
// Tide's leaf index) in one static Embree scene, traced on the same rays by a fixed number of
// std::threads with rtcIntersect1 / rtcOccluded1 (one ray per call) or the stream calls
// rtcIntersect1M / rtcOccluded1M (kStreamSize rays per call).
#pragma once
#include <embree3/rtcore.h>

#include <string>
#include <vector>

#include "kernels/shared/geometry.h"
#include "throughput/native.h"
#include "throughput/rays.h"

namespace tide::bench {
enum class EmbreeCall { One, Stream };
const char* embree_call_name(EmbreeCall c);  // "embree1", "embree1M"

class EmbreeTracer {
  public:
    static constexpr size_t kStreamSize = 256;

    // Builds the scene (high build quality); build_seconds() says how long that took.
    EmbreeTracer(const std::vector<Triangle>& tris, int threads);
    ~EmbreeTracer();
    EmbreeTracer(const EmbreeTracer&) = delete;
    EmbreeTracer& operator=(const EmbreeTracer&) = delete;

    // All rays of `batch` (t and prim of `out`, resized to fit; see Hits).
    void trace(const RayBatch& batch, EmbreeCall call, Hits& out) const;
    // Rays `index[k]` of the batch, one at a time: the reference for the mismatch check.
    void trace_sample(const RayBatch& batch, const std::vector<size_t>& index, Hits& out) const;
    double build_seconds() const { return build_seconds_; }
    std::string version() const;

  private:
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    int threads_;
    double build_seconds_ = 0.0;
    std::string error_;  // the first error Embree reported
};
}  // namespace tide::bench
