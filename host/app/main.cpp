// tide: the command line. `tide render [SCENE] [options]`, `tide devices`.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <unistd.h>

#include "cl/device.h"
#include "error.h"
#include "render/image_io.h"
#include "render/render.h"
#include "scene/device_scene.h"
#include "scene/scene.h"

namespace {
using namespace tide;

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

std::map<std::string, std::string> parse_defines(const std::vector<std::string>& list) {
    std::map<std::string, std::string> out;
    for (const std::string& d : list) {
        size_t eq = d.find('=');
        if (eq == std::string::npos || eq == 0) throw Error("-D " + d + ": expected name=value");
        out[d.substr(0, eq)] = d.substr(eq + 1);
    }
    return out;
}

std::string format_count(double v) {
    char buf[32];
    if (v >= 1e6)
        std::snprintf(buf, sizeof buf, "%.2fM", v / 1e6);
    else if (v >= 1e3)
        std::snprintf(buf, sizeof buf, "%.1fk", v / 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
}

int run_devices() {
    std::vector<DeviceInfo> all = list_devices();
    if (all.empty())
        throw Error("no OpenCL device found (is an ICD such as pocl-opencl-icd installed?)");
    std::string platform;
    for (const DeviceInfo& d : all) {
        if (d.platform_name != platform) {
            platform = d.platform_name;
            std::printf("platform: %s\n", platform.c_str());
        }
        std::printf("  %d: %s (%s, %u compute units, %llu MiB, %s, driver %s)\n", d.index,
                    d.name.c_str(), d.is_gpu ? "GPU" : "not a GPU", d.compute_units,
                    static_cast<unsigned long long>(d.global_mem >> 20), d.c_version.c_str(),
                    d.driver.c_str());
    }
    return 0;
}

// What a scene holds and what the kernels will be built with.
int run_info(const std::string& spec, const std::vector<std::string>& defines) {
    Scene scene = load_scene(spec, parse_defines(defines));
    DeviceScene d = prepare_scene(scene);
    std::printf("scene %s: %zu triangles, %zu spheres, %zu materials, %zu textures\n", spec.c_str(),
                scene.triangles.size(), scene.spheres.size(), scene.materials.size(),
                scene.textures.size());
    std::printf(
        "lights: %u (%u emissive triangles, %u emissive spheres, %u point, %u environment)\n",
        d.lights.count, d.lights_of_kind[TIDE_LIGHT_TRIANGLE], d.lights_of_kind[TIDE_LIGHT_SPHERE],
        d.lights_of_kind[TIDE_LIGHT_POINT], d.lights_of_kind[TIDE_LIGHT_ENV]);
    for (size_t i = 0; i < scene.textures.size(); ++i) {
        const SceneTexture& t = scene.textures[i];
        if (t.kind == SceneTexture::Bitmap)
            std::printf("texture %zu: bitmap %s, %dx%d\n", i, t.name.c_str(), t.width, t.height);
        else
            std::printf("texture %zu: checkerboard %s\n", i, t.name.c_str());
    }
    std::printf("features: %s\n", d.feature_list().c_str());
    // BRDF type names from the shade stage names ("shade_<type>").
    auto type_name = [](uint32_t t) { return stage_name(shade_stage(t)) + 6; };
    std::vector<int> count(TIDE_BRDF_TYPES, 0);
    for (const SceneMaterial& m : scene.materials) count[m.type]++;
    std::printf("materials by type:");
    for (uint32_t t = 0; t < TIDE_BRDF_TYPES; ++t)
        if (count[t]) std::printf(" %s %d", type_name(t), count[t]);
    std::printf("\nshade kernels:");
    for (uint32_t t : d.brdf_types) std::printf(" %s", stage_name(shade_stage(t)));
    std::printf("\nbuild options: %s\n", d.build_options().c_str());
    std::printf("BVH: %zu nodes, depth %d, built in %.3f s\n", d.bvh.nodes.size(), d.bvh.depth,
                d.build_seconds);
    std::printf("camera: %dx%d default, vertical fov %.2f degrees\n", scene.width, scene.height,
                scene.camera.vfov_deg);
    return 0;
}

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
        if (r.nan_dropped)
            std::printf("warning: %u samples were NaN or Inf and were counted as black\n",
                        r.nan_dropped);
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

int main(int argc, char** argv) {
    CLI::App app{"tide: an OpenCL wavefront path tracer"};
    app.require_subcommand(1);
    RenderArgs ra;
    CLI::App* render = app.add_subcommand("render", "render a scene to images");
    render->add_option("scene", ra.scene, "scene file or built-in name (cornell, furnace)")
        ->capture_default_str();
    render->add_option("--spp", ra.spp, "samples per pixel")->capture_default_str();
    render->add_option("--width", ra.width, "image width (default: the scene's)")
        ->check(CLI::PositiveNumber);
    render->add_option("--height", ra.height, "image height (default: the scene's)")
        ->check(CLI::PositiveNumber);
    render
        ->add_option("--max-depth", ra.max_depth,
                     "longest path in vertices after the camera, as Mitsuba's max_depth "
                     "(1: emitters only, 2: direct light, -1: unlimited)")
        ->capture_default_str();
    render->add_option("--seed", ra.seed, "random seed")->capture_default_str();
    render
        ->add_option("--rr-depth", ra.rr_depth,
                     "depth from which Russian roulette applies (default: the scene's, else 5)")
        ->check(CLI::NonNegativeNumber);
    render->add_option("--out", ra.outputs,
                       "output image, format from the extension "
                       "(.exr keeps float radiance and metadata); repeatable");
    render->add_option("--device", ra.device, "device index or name substring (see tide devices)");
    render->add_option("--time-limit", ra.time_limit, "stop after this many seconds")
        ->check(CLI::NonNegativeNumber);
    render->add_option("--paths", ra.paths, "paths in flight (default: sized from device memory)")
        ->check(CLI::PositiveNumber);
    render->add_flag("--quiet,-q", ra.quiet, "print nothing but errors");
    render
        ->add_option("--estimator", ra.estimator,
                     "mis: next-event estimation and BRDF sampling by MIS; nee or bsdf alone")
        ->transform(CLI::CheckedTransformer(std::map<std::string, Estimator>{
            {"mis", Estimator::Mis}, {"nee", Estimator::Nee}, {"bsdf", Estimator::Bsdf}}))
        ->default_str("mis");
    render
        ->add_option("--light-pick", ra.light_pick,
                     "next-event light choice: by potential contribution at the shading point "
                     "(every light up to 64, else through a light BVH), by power, or uniform")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, LightPick>{{"contribution", LightPick::Contribution},
                                             {"power", LightPick::Power},
                                             {"uniform", LightPick::Uniform}}))
        ->default_str("power");
    render
        ->add_option("--triangle-sampling", ra.triangle_sampling,
                     "triangle lights: area (uniform by area) or spherical (uniform in solid "
                     "angle, Arvo 1995, where it is between 3e-4 and 6.22 sr, else by area)")
        ->check(CLI::IsMember({"spherical", "area"}))
        ->capture_default_str();
    render->add_option("--hemisphere", ra.hemisphere, "Lambert sampling: cosine or uniform")
        ->check(CLI::IsMember({"cosine", "uniform"}))
        ->capture_default_str();
    render
        ->add_option("--clamp", ra.clamp,
                     "firefly clamp: the longest contribution (RGB length) a light path adds; "
                     "inf: none")
        ->capture_default_str();
    render
        ->add_option("--sort", ra.pipeline.sort,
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
        ->add_option("--kernels", ra.pipeline.kernels,
                     "specialized: built for the scene's features; generic: every feature on "
                     "(for comparison); never changes the image")
        ->transform(CLI::CheckedTransformer(std::map<std::string, KernelMode>{
            {"specialized", KernelMode::Specialized}, {"generic", KernelMode::Generic}}))
        ->default_str("specialized");
    render->add_option("-D", ra.defines, "name=value for a Mitsuba scene's $name (repeatable)");
    CLI::App* devices = app.add_subcommand("devices", "list OpenCL platforms and devices");
    std::string info_scene = "cornell";
    CLI::App* info = app.add_subcommand("info",
                                        "what a scene holds: triangles, materials, lights, "
                                        "kernel features, BVH");
    info->add_option("scene", info_scene, "scene file or built-in name")->capture_default_str();
    std::vector<std::string> info_defines;
    info->add_option("-D", info_defines, "name=value for a Mitsuba scene's $name (repeatable)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (*devices) return run_devices();
        if (*info) return run_info(info_scene, info_defines);
        ra.spp_given = render->count("--spp") > 0;
        ra.depth_given = render->count("--max-depth") > 0;
        ra.seed_given = render->count("--seed") > 0;
        return run_render(ra);
    } catch (const tide::Error& e) {
        std::string msg = e.what();
        std::fprintf(stderr, "tide: error: %s\n", msg.c_str());
        return 1;
    } catch (const cl::Error& e) {
        std::fprintf(stderr, "tide: OpenCL error: %s (%d)\n", e.what(), e.err());
        return 1;
    } catch (const std::exception& e) {  // a bug, still reported rather than a crash
        std::fprintf(stderr, "tide: internal error: %s\n", e.what());
        return 2;
    }
}
