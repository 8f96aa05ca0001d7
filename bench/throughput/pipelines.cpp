#include "throughput/pipelines.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "render/megakernel.h"
#include "render/wavefront.h"
#include "scene/device_scene.h"

namespace tide::bench {
namespace {
const char* const kNames[2] = {enum_name(Pipeline::Wavefront), enum_name(Pipeline::Megakernel)};

// One pass: every sample of the image, wave after wave, then wait for the device.
template <typename Pipe>
void render_pass(Pipe& pipe, uint64_t samples) {
    for (uint64_t done = 0; done < samples;) {
        const uint64_t end = pipe.wave_end(done, samples);  // as render() cuts them
        pipe.run_wave(done, end - done);
        done = end;
    }
    pipe.finish();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

double PipelineComparison::ratio() const {
    return timing[0].median_mrays / timing[1].median_mrays;
}

PipelineComparison compare_pipelines(const Scene& scene, const DeviceInfo& device, int size,
                                     uint32_t spp, int repeats, double min_seconds) {
    DeviceScene ds = prepare_scene(scene);
    Camera cam = make_camera(scene.camera, size, size);
    IntegratorSettings settings;  // the defaults, as the profiled render
    PipelineSettings wp, mp;
    mp.pipeline = Pipeline::Megakernel;
    PipelineComparison c;
    c.size = size;
    c.spp = spp;
    c.brdf_types = ds.brdf_types.size();
    c.samples = static_cast<uint64_t>(size) * size * spp;
    auto t0 = std::chrono::steady_clock::now();
    // The pool sized as render() sizes it: at most one slot per sample of the pass (a larger
    // pool would make generate and regenerate walk slots that never start a path).
    Wavefront wf(device, ds, cam, settings, wp, 0, false, c.samples);
    c.setup_s[0] = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    // The megakernel's waves are the wavefront's pool size, so both have as many paths in
    // flight.
    Megakernel mk(device, ds, cam, settings, mp, wf.paths());
    c.setup_s[1] = seconds_since(t0);
    c.paths = static_cast<size_t>(std::min<uint64_t>(wf.paths(), c.samples));
    c.build[0] = wf.build_report();
    c.build[1] = mk.build_report();
    std::vector<Timed> runs = {{kNames[0], [&] { render_pass(wf, c.samples); }, {}},
                               {kNames[1], [&] { render_pass(mk, c.samples); }, {}}};
    time_in_turns(runs, c.samples, repeats, min_seconds);
    for (int i = 0; i < 2; ++i) c.timing[i] = runs[i].timing;
    return c;
}

void print_pipelines(const std::string& scene, const PipelineComparison& c) {
    std::printf(
        "pipelines: %s %dx%d, %u spp (%llu samples per pass, %zu paths in flight), %zu BRDF "
        "types; first pass beyond a median one (ms): wavefront %.1f, megakernel %.1f; builds "
        "(s): wavefront %.2f (%s), megakernel %.2f (%s)\n",
        scene.c_str(), c.size, c.size, c.spp, static_cast<unsigned long long>(c.samples), c.paths,
        c.brdf_types, c.timing[0].first_ms - c.timing[0].median_ms,
        c.timing[1].first_ms - c.timing[1].median_ms, c.build[0].seconds, cache_state(c.build[0]),
        c.build[1].seconds, cache_state(c.build[1]));
    std::printf("%-10s %-12s %9s %9s | %s\n", "pipelines", "scene", "wavefront", "megakernel",
                "wavefront/megakernel (M samples/s, median)");
    std::printf("%-10s %-12s %9.3f %9.3f | %.2f\n", "pipelines", scene.c_str(),
                c.timing[0].median_mrays, c.timing[1].median_mrays, c.ratio());
}

nlohmann::ordered_json to_json(const PipelineComparison& c) {
    nlohmann::ordered_json j = {{"size", c.size},
                                {"spp", c.spp},
                                {"brdf_types", c.brdf_types},
                                {"samples_per_pass", c.samples},
                                {"paths_per_wave", c.paths}};
    for (int i = 0; i < 2; ++i) {
        const Timing& t = c.timing[i];
        j[kNames[i]] = {{"setup_s", c.setup_s[i]},
                        {"build_s", c.build[i].seconds},
                        {"build_cache_hit", c.build[i].cache_hit},
                        {"first_ms", t.first_ms},
                        {"first_pass_extra_ms", t.first_ms - t.median_ms},
                        {"passes_per_repeat", t.passes},
                        {"repeat_ms", t.ms},
                        {"min_ms", t.min_ms},
                        {"median_ms", t.median_ms},
                        {"best_msamples_per_s", t.best_mrays},
                        {"median_msamples_per_s", t.median_mrays}};
    }
    j["wavefront/megakernel"] = c.ratio();
    return j;
}
}  // namespace tide::bench
