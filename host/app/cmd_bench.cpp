// `tide bench throughput`: traversal throughput of the OpenCL kernels against a native build of
// the same algorithm and against Embree, on the same rays (bench/throughput/). `tide bench
// peers`: Tide against Mitsuba 3 on the same scene files, speed and error (bench/peers/).
// `tide bench convergence`: error against time per scene and configuration
// (bench/convergence/).
#include <memory>

#include "app/commands.h"
#include "app/option_values.h"
#include "convergence/convergence.h"
#include "peers/peers.h"
#include "throughput/throughput.h"

namespace tide::app {
namespace {
// What the benches' numeric options accept (checked while parsing: app/option_values.h).
const Accepted kSpp = Accepted::whole(1, 1 << 20), kSize = Accepted::whole(1, 8192),
               kThreads = Accepted::whole(1, 1024), kRays = Accepted::whole(1, 1 << 26);

CLI::App* add_convergence_command(CLI::App* bench, convergence::ConvergenceOptions& o) {
    CLI::App* c = bench->add_subcommand(
        "convergence",
        "MSE, relMSE and efficiency against time per scene and configuration, against a cached "
        "reference; CSV, JSON, PNG plots, summary.md");
    c->add_option("--scenes", o.scenes,
                  "built-in names, names of scenes/*.xml, or files (default: cornell, veach-mis, "
                  "gallery, env-lit)")
        ->delimiter(',');
    c->add_option("--configs", o.configs,
                  "configurations (default: all): baseline, estimator=nee, estimator=bsdf, "
                  "hemisphere=uniform, light-pick=contribution, light-pick=uniform, "
                  "sampler=sobol, sort=type, sort=material, clamp=on")
        ->delimiter(',');
    accept(c->add_option("--min-spp", o.min_spp, "first spp (doubled up to --max-spp)"), kSpp)
        ->capture_default_str();
    accept(c->add_option("--max-spp", o.max_spp, "largest spp"), kSpp)->capture_default_str();
    accept(c->add_option("--reference-factor", o.reference_factor,
                         "reference spp = this x --max-spp (at least 16)"),
           Accepted::whole(16, 1024))
        ->capture_default_str();
    accept(c->add_option("--width", o.width, "image width"), Accepted::whole(1, 16384))
        ->capture_default_str();
    accept(c->add_option("--height", o.height, "image height (0: from the scene's aspect ratio)"),
           Accepted::whole(0, 16384))
        ->capture_default_str();
    accept(c->add_option("--seed", o.seed,
                         "seed of the measured renders (the reference: seed + 1000)"),
           Accepted::whole(0, UINT32_MAX))
        ->capture_default_str();
    accept(
        c->add_option("--rounds", o.rounds,
                      "rounds over all configurations (interleaved); each step keeps its shortest "
                      "time"),
        Accepted::whole(1, 1000))
        ->capture_default_str();
    c->add_option("--out", o.out, "output directory")->capture_default_str();
    c->add_option("--cache", o.cache,
                  "reference cache directory (default: the kernel cache's, convergence/)");
    c->add_option("--device", o.device, "OpenCL device index or name substring");
    c->add_flag("!--no-plots", o.plots, "write no PNG plots");
    return c;
}
}  // namespace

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
    accept(t->add_option("--rays", o->rays, "rays per batch"), kRays)->capture_default_str();
    accept(t->add_option("--repeats", o->repeats, "timed repeats per tracer"),
           Accepted::whole(1, 1000))
        ->capture_default_str();
    accept(t->add_option("--min-time", o->min_seconds, "least seconds per repeat"),
           Accepted::at_least(0.0, "seconds"))
        ->capture_default_str();
    accept(t->add_option("--threads", o->threads, "threads of the native and Embree tracers"),
           kThreads)
        ->capture_default_str();
    accept(t->add_option("--check", o->check_rays, "rays per batch checked against Embree"),
           Accepted::whole(0, 1 << 26))
        ->capture_default_str();
    accept(
        t->add_option("--render-size", o->render_size, "profiled render: image width and height"),
        kSize)
        ->capture_default_str();
    accept(t->add_option(
               "--render-spp", o->render_spp,
               "profiled render: samples per pixel (0: none); per-stage ms per bounce, queue "
               "occupancy"),
           Accepted::whole(0, 1 << 20))
        ->capture_default_str();
    accept(t->add_option("--pipeline-spp", o->pipeline_spp,
                         "wavefront against megakernel: samples per pixel of each timed render (of "
                         "--render-size pixels squared; 0: none)"),
           Accepted::whole(0, 1 << 20))
        ->capture_default_str();
    t->add_option("--device", o->device, "OpenCL device index or name substring");
    t->add_option("--json", o->json, "also write every figure and ratio to this JSON file");

    auto p = std::make_shared<bench::PeersOptions>();
    CLI::App* c = bench->add_subcommand(
        "peers",
        "Tide against Mitsuba 3 (llvm_ad_rgb, scalar_rgb) on the same scenes: samples/s, MSE "
        "against one reference, their ratios");
    c->add_option("--scenes", p->scenes, "scene files (default: every scenes/*.xml)")
        ->delimiter(',');
    c->add_option("--python", p->python,
                  "the Python that imports mitsuba (default: $TIDE_PEERS_PYTHON, else python3)");
    c->add_option("--variants", p->variants, "Mitsuba variants: llvm_ad_rgb, scalar_rgb")
        ->delimiter(',')
        ->capture_default_str();
    accept(c->add_option("--width", p->width, "image width (the height keeps the scene's aspect)"),
           kSize)
        ->capture_default_str();
    accept(c->add_option("--spp", p->spp, "samples per pixel of the timed renders"), kSpp)
        ->capture_default_str();
    accept(c->add_option("--max-depth", p->max_depth,
                         "force this path depth (Mitsuba's max_depth) on every renderer "
                         "(default: each file's own)"),
           Accepted::whole(1, 1024));
    c->add_flag("--box-filter", p->box_filter,
                "force a box pixel filter on every renderer (default: each file's own; "
                "Mitsuba's default is a Gaussian)");
    accept(c->add_option("--repeats", p->repeats, "timed renders per renderer (seeds 0, 1, ...)"),
           Accepted::whole(1, 100))
        ->capture_default_str();
    accept(c->add_option("--threads", p->threads,
                         "threads of Dr.Jit and of PoCL (POCL_CPU_MAX_CU_NUM)"),
           kThreads)
        ->capture_default_str();
    accept(
        c->add_option("--ref-spp", p->ref_spp, "spp of the common reference (Mitsuba llvm_ad_rgb)"),
        Accepted::whole(2, 1 << 20))
        ->capture_default_str();
    accept(c->add_option("--tide-ref-spp", p->tide_ref_spp,
                         "spp of Tide's high-spp image (its bias against the reference)"),
           Accepted::whole(2, 1 << 20))
        ->capture_default_str();
    c->add_option("--device", p->device, "OpenCL device index or name substring");
    c->add_option("--keep", p->keep, "keep the timed images in this directory");
    c->add_option("--json", p->json, "also write every figure and ratio to this JSON file");
    auto co = std::make_shared<convergence::ConvergenceOptions>();
    CLI::App* cv = add_convergence_command(bench, *co);
    return {bench, [o, t, p, co, cv] {
                if (*t) return bench::run_throughput(*o);
                if (*cv) return convergence::run_convergence(*co);
                return bench::run_peers(*p);
            }};
}
}  // namespace tide::app
