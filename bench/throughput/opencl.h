// The OpenCL side of the throughput bench: the real extend and connect kernels
// (kernels/extend.cl, kernels/connect.cl) on a path-state pool filled from a ray batch, and
// trace_counters.cl (this directory), bvh_trace built with TIDE_COUNTERS, for the work per ray.
#pragma once
#include <CL/opencl.hpp>
#include <cstdint>

#include "cl/device.h"
#include "cl/program.h"
#include "render/kernel_args.h"
#include "render/path_state.h"
#include "scene/device_scene.h"
#include "throughput/native.h"
#include "throughput/rays.h"

namespace tide::bench {
struct TraceCounts {
    double node_visits = 0.0, tri_tests = 0.0;  // means per ray
};

class ClTracer {
  public:
    // A pool of `capacity` paths; builds both programs (build_report() is the stage kernels').
    ClTracer(const DeviceInfo& device, const DeviceScene& scene, size_t capacity);

    // Writes the batch into the path state: org/dir, depth 1 (diffuse) or 0 with tmax
    // (camera rays), or the shadow ray columns with a unit contribution.
    void load(const RayBatch& batch);
    // One launch of extend (or connect, for an any-hit batch) over the loaded batch, finished.
    void run();
    // What the launches found (see Hits): hit_t/hit_prim, or whether connect added light.
    void read(Hits& out);
    TraceCounts counts();  // runs trace_counters over the loaded batch
    const BuildReport& build_report() const { return build_; }
    double counters_build_seconds() const { return counters_build_.seconds; }

  private:
    const RayBatch* batch_ = nullptr;
    cl::Context context_;
    cl::CommandQueue queue_;
    cl::Kernel extend_, connect_, counters_;
    SceneBuffers scene_;
    KernelArgs args_;  // extend's and connect's, as the render sets them
    cl::Buffer slots_, visits_, tests_, drops_;
    PathStateBuffers state_;
    size_t capacity_;
    BuildReport build_, counters_build_;
};
}  // namespace tide::bench
