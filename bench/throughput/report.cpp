#include "throughput/report.h"

#include <cstdio>

namespace tide::bench {
namespace {
nlohmann::ordered_json timing_json(const Timing& t) {
    return {{"first_ms", t.first_ms},
            {"first_launch_extra_ms", t.first_ms - t.median_ms},
            {"passes_per_repeat", t.passes},
            {"repeat_ms", t.ms},
            {"min_ms", t.min_ms},
            {"median_ms", t.median_ms},
            {"best_mrays_per_s", t.best_mrays},
            {"median_mrays_per_s", t.median_mrays}};
}
}  // namespace

double BatchResult::ratio(size_t k) const {
    return tracers[0].timing.median_mrays / tracers[k].timing.median_mrays;
}

void print_scene(const SceneResult& s) {
    std::printf(
        "\nscene %s: %zu triangles; Tide BVH %zu nodes, depth %d, built in %.2f s; "
        "Embree BVH built in %.2f s\n",
        s.name.c_str(), s.triangles, s.bvh_nodes, s.bvh_depth, s.bvh_seconds, s.embree_seconds);
    std::printf(
        "OpenCL build %.3f s (%s), counters build %.3f s; first launch (ms, beyond a "
        "median pass):",
        s.opencl_build.seconds, cache_state(s.opencl_build), s.counters_build_seconds);
    for (const BatchResult& b : s.batches) {
        const Timing& t = b.tracers[0].timing;
        std::printf(" %s %s %.1f", b.name.c_str(), b.kernel.c_str(), t.first_ms - t.median_ms);
    }
    std::printf("\n%-8s %-7s %7s |", "batch", "kernel", "rays");
    for (const Timed& t : s.batches.front().tracers) std::printf(" %15s", t.name.c_str());
    std::printf(" | cl/native cl/embree1 cl/embree1M | nodes/ray tris/ray | mismatch cl native\n");
    for (const BatchResult& b : s.batches) {
        std::printf("%-8s %-7s %7zu |", b.name.c_str(), b.kernel.c_str(), b.rays);
        for (const Timed& t : b.tracers)
            std::printf(" %7.2f/%-7.2f", t.timing.median_mrays, t.timing.best_mrays);
        std::printf(" | %9.2f %10.2f %11.2f | %9.1f %8.1f | %5zu %5zu of %zu\n", b.ratio(1),
                    b.ratio(2), b.ratio(3), b.counts.node_visits, b.counts.tri_tests,
                    b.mismatch_opencl, b.mismatch_native, b.checked);
    }
}

void print_pipeline_summary(const std::vector<SceneResult>& scenes) {
    bool any = false;
    for (const SceneResult& s : scenes) any |= s.has_pipelines;
    if (!any) return;
    std::printf("\nwavefront against megakernel, M samples/s (median/best of the repeats):\n");
    std::printf("%-8s %-12s %5s %15s %15s | %s\n", "summary", "scene", "types", "wavefront",
                "megakernel", "wavefront/megakernel");
    for (const SceneResult& s : scenes) {
        if (!s.has_pipelines) continue;
        const PipelineComparison& c = s.pipelines;
        std::printf("%-8s %-12s %5zu %7.3f/%-7.3f %7.3f/%-7.3f | %.2f\n", "summary", s.name.c_str(),
                    c.brdf_types, c.timing[0].median_mrays, c.timing[0].best_mrays,
                    c.timing[1].median_mrays, c.timing[1].best_mrays, c.ratio());
    }
}

nlohmann::ordered_json to_json(const RunInfo& run, const std::vector<SceneResult>& scenes) {
    nlohmann::ordered_json j = {{"device", run.device},
                                {"embree_version", run.embree_version},
                                {"rays_per_batch", run.rays},
                                {"threads", run.threads},
                                {"repeats", run.repeats},
                                {"min_seconds_per_repeat", run.min_seconds},
                                {"check_rays", run.check_rays},
                                {"load_average_before", run.load_before},
                                {"load_average_after", run.load_after}};
    nlohmann::ordered_json js = nlohmann::ordered_json::array();
    for (const SceneResult& s : scenes) {
        nlohmann::ordered_json jb = nlohmann::ordered_json::array();
        for (const BatchResult& b : s.batches) {
            nlohmann::ordered_json tr, ratios;
            for (size_t k = 0; k < b.tracers.size(); ++k) {
                tr[b.tracers[k].name] = timing_json(b.tracers[k].timing);
                if (k > 0) ratios["opencl/" + b.tracers[k].name] = b.ratio(k);
            }
            jb.push_back(
                {{"batch", b.name},
                 {"kernel", b.kernel},
                 {"rays", b.rays},
                 {"mrays_per_s", tr},
                 {"ratios_of_median", ratios},
                 {"node_visits_per_ray", b.counts.node_visits},
                 {"tri_tests_per_ray", b.counts.tri_tests},
                 {"checked_rays", b.checked},
                 {"mismatches", {{"opencl", b.mismatch_opencl}, {"native", b.mismatch_native}}}});
        }
        js.push_back({{"scene", s.name},
                      {"triangles", s.triangles},
                      {"bvh_nodes", s.bvh_nodes},
                      {"bvh_depth", s.bvh_depth},
                      {"bvh_build_s", s.bvh_seconds},
                      {"embree_build_s", s.embree_seconds},
                      {"opencl_build_s", s.opencl_build.seconds},
                      {"opencl_cache_hit", s.opencl_build.cache_hit},
                      {"counters_build_s", s.counters_build_seconds},
                      {"batches", jb}});
        if (s.has_profile) js.back()["render_profile"] = to_json(s.profile);
        if (s.has_pipelines) js.back()["pipelines"] = to_json(s.pipelines);
    }
    j["scenes"] = js;
    return j;
}
}  // namespace tide::bench
