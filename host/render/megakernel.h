// The megakernel pipeline (--pipeline megakernel): the wavefront's path tracer as one kernel
// (kernels/megakernel.cl) in which a work-item traces one path from the camera to its end,
// then the accumulate kernel, which adds the wave into the film. Built with the same -D options as
// the wavefront's kernels and the same path-state layout, it renders the same image bit for bit; it
// is there to measure what the wavefront's queues and per-type kernels buy (tide bench throughput).
// The same interface as Wavefront, so render() drives either.
#pragma once
#include <CL/opencl.hpp>
#include <algorithm>
#include <cstdint>

#include "render/wavefront.h"

namespace tide {
class Megakernel : public PipelineBase {
  public:
    // `paths`: the most samples in one wave (work-items of one launch); 0 sizes it from
    // device memory to at most `max_paths`, as Wavefront's pool (pool_paths). Throws
    // tide::Error for wavefront-only settings.
    Megakernel(const DeviceInfo& device, const DeviceScene& scene, const Camera& camera,
               const IntegratorSettings& settings, const PipelineSettings& pipeline, size_t paths,
               bool profile = false, uint64_t max_paths = UINT64_MAX);

    SortMode sort_mode() const { return SortMode::None; }
    // Device memory per path: the path state only (no queues).
    static size_t bytes_per_path(uint32_t groups, Precision precision);
    size_t bytes_per_path() const { return state_.bytes_per_path(); }

    // The end of the wave that starts at linear sample `begin`: one sample per slot.
    uint64_t wave_end(uint64_t begin, uint64_t end) const { return std::min(end, begin + paths_); }
    // Traces linear samples [begin, begin + n) with n <= paths() and adds them to the film;
    // the stats count the megakernel and accumulate at bounce 0.
    void run_wave(uint64_t begin, uint64_t n);

  private:
    cl::Kernel megakernel_, accumulate_;
};
}  // namespace tide
