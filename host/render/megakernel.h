// The megakernel pipeline (--pipeline megakernel): the wavefront's path tracer as one kernel
// (kernels/megakernel.cl) in which a work-item traces one path from the camera to its end,
// then the wavefront's accumulate kernel. Built with the same -D options as the wavefront's
// kernels and the same path-state layout, it renders the same image bit for bit; it is there
// to measure what the wavefront's queues and per-type kernels buy (tide bench throughput).
// The same interface as Wavefront, so render() drives either.
#pragma once
#include <CL/opencl.hpp>
#include <cstdint>

#include "render/wavefront.h"

namespace tide {
class Megakernel {
  public:
    // `paths`: the most samples in one wave (work-items of one launch); 0 sizes it from
    // device memory to at most `max_paths`, as Wavefront's pool (pool_paths). Throws
    // tide::Error for wavefront-only settings.
    Megakernel(const DeviceInfo& device, const DeviceScene& scene, const Camera& camera,
               const IntegratorSettings& settings, const PipelineSettings& pipeline, size_t paths,
               bool profile = false, uint64_t max_paths = UINT64_MAX);

    size_t paths() const { return paths_; }
    SortMode sort_mode() const { return SortMode::None; }
    const BuildReport& build_report() const { return build_; }
    // Device memory per path: the path state only (no queues).
    static size_t bytes_per_path(uint32_t groups, Precision precision);
    size_t bytes_per_path() const { return state_.bytes_per_path(); }

    // Traces linear samples [begin, begin + n) with n <= paths() and adds them to the film.
    void run_wave(uint64_t begin, uint32_t n);
    void finish() { queue_.finish(); }  // waits for the waves enqueued

    Film read_film();
    DropCounts drop_counts();
    const StageStats& stats() const { return stats_; }  // megakernel, accumulate (bounce 0)

  private:
    void launch(Stage s, cl::Kernel& k, uint32_t n);

    cl::Context context_;
    cl::CommandQueue queue_;
    Camera camera_;
    BuildReport build_;
    size_t paths_ = 0;
    bool profile_ = false;
    cl::Kernel megakernel_, accumulate_;
    SceneBuffers scene_;
    cl::Buffer tri_normals_, tri_uvs_;  // scene_'s, or zeros for generic kernels without them
    PathStateBuffers state_;
    cl::Buffer counters_, film_;
    AovBuffers aov_;
    StageStats stats_;
};
}  // namespace tide
