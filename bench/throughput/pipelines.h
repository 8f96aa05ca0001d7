// The wavefront against the megakernel of the same code (host/render/megakernel.h): samples/s
// of full renders of a bench scene, the two pipelines built once each and timed in turns
// (timing.h), same image size, spp, wave size and settings, so the images are the same bit
// for bit and only the speed differs.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "cl/device.h"
#include "cl/program.h"
#include "scene/scene.h"
#include "throughput/timing.h"

namespace tide::bench {
struct PipelineComparison {
    int size = 0;
    uint32_t spp = 0;
    size_t brdf_types = 0;           // in the scene
    uint64_t samples = 0;            // per pass: size x size x spp
    size_t paths = 0;                // per wave, both pipelines
    double setup_s[2] = {0.0, 0.0};  // construction: program build, upload (not timed)
    BuildReport build[2];
    Timing timing[2];      // [0] wavefront, [1] megakernel; "mrays" there are M samples/s
    double ratio() const;  // wavefront / megakernel, of the median samples/s
};

// Renders size x size pixels at `spp` per pass; `repeats` timed repeats of >= min_seconds.
PipelineComparison compare_pipelines(const Scene& scene, const DeviceInfo& device, int size,
                                     uint32_t spp, int repeats, double min_seconds);
void print_pipelines(const std::string& scene, const PipelineComparison& c);
nlohmann::ordered_json to_json(const PipelineComparison& c);
}  // namespace tide::bench
