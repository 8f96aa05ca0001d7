// Results of `tide bench throughput` and their two forms: the printed tables and the JSON.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "throughput/opencl.h"
#include "throughput/pipelines.h"
#include "throughput/render_profile.h"
#include "throughput/timing.h"

namespace tide::bench {
struct BatchResult {
    std::string name, kernel;  // "primary", "extend"
    size_t rays = 0;
    std::vector<Timed> tracers;  // opencl, native, embree1, embree1M in that order
    TraceCounts counts;
    size_t checked = 0;  // rays of the sample checked against Embree
    size_t mismatch_opencl = 0, mismatch_native = 0;
    // OpenCL's median Mrays/s over tracer k's.
    double ratio(size_t k) const;
};

struct SceneResult {
    std::string name;
    size_t triangles = 0, bvh_nodes = 0;
    int bvh_depth = 0;
    double bvh_seconds = 0.0, embree_seconds = 0.0;
    BuildReport opencl_build;
    double counters_build_seconds = 0.0;
    std::vector<BatchResult> batches;
    bool has_profile = false;  // a profiled render was asked for
    RenderProfile profile;
    bool has_pipelines = false;  // the wavefront against the megakernel was asked for
    PipelineComparison pipelines;
};

struct RunInfo {
    std::string device, embree_version, load_before, load_after;
    size_t rays = 0, check_rays = 0;
    int threads = 0, repeats = 0;
    double min_seconds = 0.0;
};

void print_scene(const SceneResult& s);
// The wavefront/megakernel table of every scene compared, at the end of the run.
void print_pipeline_summary(const std::vector<SceneResult>& scenes);
nlohmann::ordered_json to_json(const RunInfo& run, const std::vector<SceneResult>& scenes);
}  // namespace tide::bench
