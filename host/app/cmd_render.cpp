// `tide render [SCENE] [options]`: one render to one or more images.
#include <cmath>
#include <cstdio>
#include <memory>
#include <unistd.h>

#include "app/commands.h"
#include "cl/device.h"
#include "error.h"
#include "render/image_io.h"
#include "render/render.h"
#include "scene/scene.h"

namespace tide::app {
namespace {
struct RenderArgs {
    std::string scene = "cornell";
    std::vector<std::string> outputs;
    std::string device;
    int width = 0, height = 0;
    uint32_t spp = 16;
    int max_depth = 16;
    uint32_t seed = 0;
    double time_limit = 0.0;
    size_t paths = 0;
    bool quiet = false;
    std::vector<std::string> defines;  // -D name=value for Mitsuba $name parameters
    Estimator estimator = Estimator::Mis;
    LightPick light_pick = LightPick::Power;
    std::string hemisphere = "cosine";
    std::string triangle_sampling = "area";
    std::string clamp = "inf";
    int rr_depth = -1;  // -1: the scene's, else 5
    PipelineSettings pipeline;
    bool spp_given = false, depth_given = false, seed_given = false;
};

int run_render(const RenderArgs& a) {
    if (a.max_depth == 0 || a.max_depth < -1)
        throw Error("--max-depth must be -1 (unlimited) or >= 1");
    Scene scene = load_scene(a.scene, parse_defines(a.defines));
    DeviceInfo device = select_device(a.device);
    RenderOptions o;
    o.width = a.width;
    o.height = a.height;
    // The scene file's settings (Mitsuba's sampler and integrator) unless given here.
    o.spp = !a.spp_given && scene.spp ? scene.spp : a.spp;
    o.integrator.max_depth = a.max_depth < 0 ? UINT32_MAX : static_cast<uint32_t>(a.max_depth);
    if (!a.depth_given && scene.max_depth) o.integrator.max_depth = scene.max_depth;
    if (scene.rr_depth) o.integrator.rr_depth = scene.rr_depth;
    if (a.rr_depth >= 0) o.integrator.rr_depth = static_cast<uint32_t>(a.rr_depth);
    o.integrator.seed =
        !a.seed_given && scene.seed >= 0 ? static_cast<uint32_t>(scene.seed) : a.seed;
    o.paths = a.paths;
    o.time_limit = a.time_limit;
    o.pipeline = a.pipeline;
    o.integrator.estimator = a.estimator;
    o.integrator.light_pick = a.light_pick;
    o.integrator.uniform_hemisphere = a.hemisphere == "uniform";
    o.integrator.spherical_triangles = a.triangle_sampling == "spherical";
    {
        char* end = nullptr;
        float c = std::strtof(a.clamp.c_str(), &end);
        if (end == a.clamp.c_str() || *end || std::isnan(c) || !(c > 0.0f))
            throw Error("--clamp " + a.clamp + ": a positive number or inf expected");
        o.integrator.clamp = c;
    }
    bool tty = !a.quiet && isatty(fileno(stderr));
    if (!a.quiet)
        std::printf("tide %s: %s on %s (%s)\n", TIDE_VERSION, a.scene.c_str(), device.name.c_str(),
                    device.platform_name.c_str());
    std::fflush(stdout);
    ProgressFn progress;
    if (tty)
        progress = [&](uint64_t done, uint64_t total, double s) {
            double rate = s > 0.0 ? done / s : 0.0;
            double eta = rate > 0.0 ? (total - done) / rate : 0.0;
            std::fprintf(stderr, "\r  %s / %s samples, %s samples/s, ETA %.0f s   ",
                         format_count(done).c_str(), format_count(total).c_str(),
                         format_count(rate).c_str(), eta);
            std::fflush(stderr);
        };
    RenderResult r = render(scene, device, o, progress);
    if (tty) std::fprintf(stderr, "\n");
    Film::Summary e = r.film.summary();
    int w = r.film.width, h = r.film.height;
    uint64_t npix = static_cast<uint64_t>(w) * h;
    if (!a.quiet) {
        std::printf("paths in flight: %zu (%zu bytes per path, device memory %llu MiB), sort %s\n",
                    r.paths, r.bytes_per_path,
                    static_cast<unsigned long long>(device.global_mem >> 20),
                    sort_mode_name(r.sort));
        std::printf("kernels: %s, built in %.2f s (kernel cache %s)\n",
                    o.pipeline.kernels == KernelMode::Generic ? "generic" : "specialized",
                    r.build.seconds, r.build.cache_hit ? "hit" : "miss");
        std::printf("rendered %dx%d, %.2f spp in %.2f s (setup %.2f s): %s samples/s\n", w, h,
                    static_cast<double>(r.samples) / npix, r.seconds, r.setup_seconds,
                    format_count(r.samples / r.seconds).c_str());
        std::printf(
            "estimated error: mean radiance %.5g +- %.2g (1 s.e.), rms per-pixel "
            "standard error %.3g (%.2f%% of the mean)\n",
            e.mean, e.mean_std_error, e.rms_std_error,
            e.mean > 0.0 ? 100.0 * e.rms_std_error / e.mean : 0.0);
        Film::ClampReport cr = r.film.clamp_report();
        if (std::isfinite(o.integrator.clamp))
            std::printf("firefly clamp %g removed %.4g (%.3g%% of the energy)\n",
                        o.integrator.clamp, cr.removed, 100.0 * cr.fraction());
        std::printf(
            "dropped for NaN/Inf: shade %u, connect %u, accumulate %u; clamped %u samples\n",
            r.drops.nan_shade, r.drops.nan_connect, r.drops.nan_accumulate, r.drops.clamped);
        if (r.nan_dropped)
            std::printf("warning: %llu samples met a NaN or Inf; their bad part counts as black\n",
                        static_cast<unsigned long long>(r.nan_dropped));
    }
    Metadata md = {
        {"tide:scene", a.scene},
        {"tide:spp", std::to_string(static_cast<double>(r.samples) / npix)},
        {"tide:seed", std::to_string(a.seed)},
        {"tide:max_depth", std::to_string(a.max_depth)},
        {"tide:render_time", std::to_string(r.seconds)},
        {"tide:device", device.name + " (" + device.platform_name + ")"},
        {"tide:version", TIDE_VERSION},
        {"tide:nan_dropped", std::to_string(r.nan_dropped)},
        {"tide:nan_shade", std::to_string(r.drops.nan_shade)},
        {"tide:nan_connect", std::to_string(r.drops.nan_connect)},
        {"tide:nan_accumulate", std::to_string(r.drops.nan_accumulate)},
        {"tide:clamped_samples", std::to_string(r.drops.clamped)},
        {"tide:clamp", a.clamp},
        {"tide:clamp_removed_fraction", std::to_string(r.film.clamp_report().fraction())},
        {"tide:estimator", a.estimator == Estimator::Mis   ? "mis"
                           : a.estimator == Estimator::Nee ? "nee"
                                                           : "bsdf"},
        {"Software", std::string("tide ") + TIDE_VERSION}};
    for (const std::string& path : a.outputs) {
        write_image(path, r.film, md);
        if (!a.quiet) std::printf("wrote %s\n", path.c_str());
    }
    return 0;
}
}  // namespace

Command add_render_command(CLI::App& app) {
    auto a = std::make_shared<RenderArgs>();
    CLI::App* render = app.add_subcommand("render", "render a scene to images");
    render->add_option("scene", a->scene, "scene file or built-in name (cornell, furnace)")
        ->capture_default_str();
    render->add_option("--spp", a->spp, "samples per pixel")->capture_default_str();
    render->add_option("--width", a->width, "image width (default: the scene's)")
        ->check(CLI::PositiveNumber);
    render->add_option("--height", a->height, "image height (default: the scene's)")
        ->check(CLI::PositiveNumber);
    render
        ->add_option("--max-depth", a->max_depth,
                     "longest path in vertices after the camera, as Mitsuba's max_depth "
                     "(1: emitters only, 2: direct light, -1: unlimited)")
        ->capture_default_str();
    render->add_option("--seed", a->seed, "random seed")->capture_default_str();
    render
        ->add_option("--rr-depth", a->rr_depth,
                     "depth from which Russian roulette applies (default: the scene's, else 5)")
        ->check(CLI::NonNegativeNumber);
    render->add_option("--out", a->outputs,
                       "output image, format from the extension "
                       "(.exr keeps float radiance and metadata); repeatable");
    render->add_option("--device", a->device, "device index or name substring (see tide devices)");
    render->add_option("--time-limit", a->time_limit, "stop after this many seconds")
        ->check(CLI::NonNegativeNumber);
    render->add_option("--paths", a->paths, "paths in flight (default: sized from device memory)")
        ->check(CLI::PositiveNumber);
    render->add_flag("--quiet,-q", a->quiet, "print nothing but errors");
    render
        ->add_option("--estimator", a->estimator,
                     "mis: next-event estimation and BRDF sampling by MIS; nee or bsdf alone")
        ->transform(CLI::CheckedTransformer(std::map<std::string, Estimator>{
            {"mis", Estimator::Mis}, {"nee", Estimator::Nee}, {"bsdf", Estimator::Bsdf}}))
        ->default_str("mis");
    render
        ->add_option("--light-pick", a->light_pick,
                     "next-event light choice: by potential contribution at the shading point "
                     "(every light up to 64, else through a light BVH), by power, or uniform")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, LightPick>{{"contribution", LightPick::Contribution},
                                             {"power", LightPick::Power},
                                             {"uniform", LightPick::Uniform}}))
        ->default_str("power");
    render
        ->add_option("--triangle-sampling", a->triangle_sampling,
                     "triangle lights: area (uniform by area) or spherical (uniform in solid "
                     "angle, Arvo 1995, where it is between 3e-4 and 6.22 sr, else by area)")
        ->check(CLI::IsMember({"spherical", "area"}))
        ->capture_default_str();
    render->add_option("--hemisphere", a->hemisphere, "Lambert sampling: cosine or uniform")
        ->check(CLI::IsMember({"cosine", "uniform"}))
        ->capture_default_str();
    render
        ->add_option("--clamp", a->clamp,
                     "firefly clamp: the longest contribution (RGB length) a light path adds; "
                     "inf: none")
        ->capture_default_str();
    render
        ->add_option("--sort", a->pipeline.sort,
                     "shade order: type or material (counting sort after extend, each shade "
                     "kernel over its range), none (each over the whole queue), auto (type when "
                     "the scene has more than 4 BRDF types, else none); never changes the image")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, SortMode>{{"auto", SortMode::Auto},
                                            {"none", SortMode::None},
                                            {"type", SortMode::Type},
                                            {"material", SortMode::Material}}))
        ->default_str("auto");
    render
        ->add_option("--kernels", a->pipeline.kernels,
                     "specialized: built for the scene's features; generic: every feature on "
                     "(for comparison); never changes the image")
        ->transform(CLI::CheckedTransformer(std::map<std::string, KernelMode>{
            {"specialized", KernelMode::Specialized}, {"generic", KernelMode::Generic}}))
        ->default_str("specialized");
    render->add_option("-D", a->defines, "name=value for a Mitsuba scene's $name (repeatable)");
    return {render, [a, render] {
                a->spp_given = render->count("--spp") > 0;
                a->depth_given = render->count("--max-depth") > 0;
                a->seed_given = render->count("--seed") > 0;
                return run_render(*a);
            }};
}
}  // namespace tide::app
