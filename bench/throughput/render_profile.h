// A full render of a bench scene with OpenCL profiling events (host/render/: StageStats):
// milliseconds of every stage per bounce, queue occupancy (paths extended at each bounce over
// the camera rays, shadow rays over paths extended) and M items/s per stage.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cl/device.h"
#include "render/wavefront.h"
#include "scene/scene.h"

namespace tide::bench {
struct RenderProfile {
    int size = 0;
    uint32_t spp = 0;
    size_t paths = 0;      // paths in flight
    double seconds = 0.0;  // the profiled render (events serialize the launches)
    double samples_per_s = 0.0;
    std::vector<int> stages;  // stages launched, as Stage indices
    StageStats stats;
};

// Renders size x size pixels at `spp` after a one-sample warm-up (program build, first launches).
RenderProfile profile_render(const Scene& scene, const DeviceInfo& device, int size, uint32_t spp);
void print_render_profile(const std::string& scene, const RenderProfile& p);
nlohmann::ordered_json to_json(const RenderProfile& p);
}  // namespace tide::bench
