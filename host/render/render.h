// One render from start to finish: scene to device, waves of samples until the sample count
// or the time limit is reached, film back. Used by `tide render`, the tests and the bench.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "cl/device.h"
#include "render/film.h"
#include "render/wavefront.h"
#include "scene/scene.h"

namespace tide {
struct RenderOptions {
    int width = 0, height = 0;  // 0: the scene's default
    uint32_t spp = 16;          // samples per pixel
    uint32_t first_sample = 0;  // renders sample indices [first_sample, first_sample + spp)
    IntegratorSettings integrator;
    PipelineSettings pipeline;  // --pipeline, --sort, --kernels: never change the image
    size_t paths = 0;           // paths in flight; 0: sized from device memory
    double time_limit = 0.0;    // seconds; 0: none. Stops after the wave that passes it.
    bool profile = false;       // per-stage times from OpenCL profiling events
    // Resuming: linear samples at the start of the range already rendered (a checkpoint's);
    // the render traces the rest and its film holds only those (merge it with the checkpoint).
    uint64_t skip = 0;
    // Set (by a signal handler, say): stop after the wave in flight. Read once per wave.
    const std::atomic<bool>* stop = nullptr;
    // Called after the first wave that ends `checkpoint_seconds` after the last call (or the
    // start) with the film so far and the linear samples of the range done (skip included).
    double checkpoint_seconds = 0.0;
    std::function<void(const Film&, uint64_t)> checkpoint;
    size_t memory_budget = 0;  // bytes for the scene, film, path pool and queues; 0: from device
};

struct RenderResult {
    Film film;
    double seconds = 0.0;        // waves only (no compile, no upload)
    double setup_seconds = 0.0;  // BVH build, program build, upload
    uint64_t samples = 0;        // traced by this call (skip excluded)
    uint64_t first_linear = 0;   // the range's first linear sample index, sample * pixels
    uint64_t linear_done = 0;    // linear samples of the range done, skip included
    bool complete = false;       // the whole range is done (no time limit or stop hit)
    uint64_t nan_dropped = 0;    // drops.nan_total(): samples dropped for NaN/Inf by any stage
    DropCounts drops;
    size_t paths = 0;  // pool used: --paths or the memory-sized default, at most the samples
    size_t bytes_per_path = 0;
    uint64_t scene_bytes = 0, film_bytes = 0;  // device memory beside the pool
    SortMode sort = SortMode::None;            // the sort used (--sort auto resolved)
    BuildReport build;                         // program build time, kernel cache hit
    std::string device;
    StageStats stats;
};

// Called after each wave with samples done so far, samples requested, seconds elapsed.
using ProgressFn = std::function<void(uint64_t, uint64_t, double)>;

RenderResult render(const Scene& scene, const DeviceInfo& device, const RenderOptions& options,
                    const ProgressFn& progress = {});
}  // namespace tide
