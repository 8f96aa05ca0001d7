// `tide bench throughput`: traversal throughput of the OpenCL kernels against a native build of
// the same algorithm and against Embree, on the same rays (bench/throughput/).
#include <memory>

#include "app/commands.h"
#include "throughput/throughput.h"

namespace tide::app {
Command add_bench_command(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "benchmarks (timings, never asserted in tests)");
    bench->require_subcommand(1);
    auto o = std::make_shared<bench::ThroughputOptions>();
    CLI::App* t = bench->add_subcommand(
        "throughput",
        "extend and connect Mrays/s: OpenCL kernels, the same BVH traversal as native C++, Embree");
    t->add_option("--scenes", o->scenes,
                  "bench scenes: cornell (32 triangles), spheres100k, mixed100k (8 BRDF "
                  "types), spheres1m (default: all)")
        ->delimiter(',');
    t->add_option("--rays", o->rays, "rays per batch")->capture_default_str();
    t->add_option("--repeats", o->repeats, "timed repeats per tracer")->capture_default_str();
    t->add_option("--min-time", o->min_seconds, "least seconds per repeat")->capture_default_str();
    t->add_option("--threads", o->threads, "threads of the native and Embree tracers")
        ->capture_default_str();
    t->add_option("--check", o->check_rays, "rays per batch checked against Embree")
        ->capture_default_str();
    t->add_option("--render-size", o->render_size, "profiled render: image width and height")
        ->capture_default_str();
    t->add_option("--render-spp", o->render_spp,
                  "profiled render: samples per pixel (0: none); per-stage ms per bounce, queue "
                  "occupancy")
        ->capture_default_str();
    t->add_option("--pipeline-spp", o->pipeline_spp,
                  "wavefront against megakernel: samples per pixel of each timed render (of "
                  "--render-size pixels squared; 0: none)")
        ->capture_default_str();
    t->add_option("--device", o->device, "OpenCL device index or name substring");
    t->add_option("--json", o->json, "also write every figure and ratio to this JSON file");
    return {bench, [o] { return bench::run_throughput(*o); }};
}
}  // namespace tide::app
