#include "app/render_args.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>

#include "app/commands.h"
#include "error.h"

namespace tide::app {
namespace {
// FNV-1a, 64 bits: identifies a scene file's bytes (a built-in scene: its name).
std::string scene_hash(const std::string& scene) {
    std::ifstream in(scene, std::ios::binary);
    std::string bytes = in ? std::string(std::istreambuf_iterator<char>(in), {}) : scene;
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

// "A:B" -> [A, B), 0 <= A < B.
void parse_samples(const std::string& s, uint32_t& first, uint32_t& count) {
    size_t colon = s.find(':');
    char* end = nullptr;
    bool ok = colon != std::string::npos && colon > 0;
    unsigned long a = 0, b = 0;
    if (ok) {
        a = std::strtoul(s.c_str(), &end, 10);
        ok = end == s.c_str() + colon;
    }
    if (ok) {
        b = std::strtoul(s.c_str() + colon + 1, &end, 10);
        ok = end != s.c_str() + colon + 1 && *end == '\0' && b > a && b <= UINT32_MAX;
    }
    if (!ok) throw Error("--samples " + s + ": expected A:B with 0 <= A < B (sample indices)");
    first = static_cast<uint32_t>(a);
    count = static_cast<uint32_t>(b - a);
}

const char* estimator_name(Estimator e) {
    return e == Estimator::Mis ? "mis" : e == Estimator::Nee ? "nee" : "bsdf";
}
const char* light_pick_name(LightPick p) {
    return p == LightPick::Power          ? "power"
           : p == LightPick::Contribution ? "contribution"
                                          : "uniform";
}
}  // namespace

void add_render_options(CLI::App* render, RenderArgs& a) {
    render->add_option("scene", a.scene, "scene file or built-in name (cornell, furnace)")
        ->capture_default_str();
    render->add_option("--spp", a.spp, "samples per pixel")->capture_default_str();
    render->add_option("--samples", a.samples,
                       "A:B renders exactly sample indices [A, B) of every pixel (for merging "
                       "partial renders with tide merge); instead of --spp");
    render->add_option("--width", a.width, "image width (default: the scene's)")
        ->check(CLI::PositiveNumber);
    render->add_option("--height", a.height, "image height (default: the scene's)")
        ->check(CLI::PositiveNumber);
    render
        ->add_option("--max-depth", a.max_depth,
                     "longest path in vertices after the camera, as Mitsuba's max_depth "
                     "(1: emitters only, 2: direct light, -1: unlimited)")
        ->capture_default_str();
    render->add_option("--seed", a.seed, "random seed")->capture_default_str();
    render
        ->add_option("--rr-depth", a.rr_depth,
                     "depth from which Russian roulette applies (default: the scene's, else 5)")
        ->check(CLI::NonNegativeNumber);
    render->add_option("--out", a.outputs,
                       "output image, format from the extension "
                       "(.exr keeps float radiance, the exact film sums and metadata); repeatable");
    render->add_option("--time-limit", a.time_limit, "stop after this many seconds")
        ->check(CLI::NonNegativeNumber);
    render->add_option("--paths", a.paths, "paths in flight (default: sized from device memory)")
        ->check(CLI::PositiveNumber);
    render
        ->add_option("--memory", a.memory_mb,
                     "device memory budget in MiB for the scene, film, path pool and queues "
                     "(default: from the device)")
        ->check(CLI::PositiveNumber);
    render
        ->add_option("--checkpoint", a.checkpoint,
                     "every this many seconds, write the outputs so far (marked partial; an "
                     ".exr output can be resumed)")
        ->check(CLI::PositiveNumber);
    render->add_option("--resume", a.resume,
                       "continue the render of this partial .exr (a checkpoint or an "
                       "interrupted render) to the requested samples");
    render->add_flag("--quiet,-q", a.quiet, "print nothing but errors");
    render
        ->add_option("--estimator", a.estimator,
                     "mis: next-event estimation and BRDF sampling by MIS; nee or bsdf alone")
        ->transform(CLI::CheckedTransformer(std::map<std::string, Estimator>{
            {"mis", Estimator::Mis}, {"nee", Estimator::Nee}, {"bsdf", Estimator::Bsdf}}))
        ->default_str("mis");
    render
        ->add_option("--light-pick", a.light_pick,
                     "next-event light choice: by potential contribution at the shading point "
                     "(every light up to 64, else through a light BVH), by power, or uniform")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, LightPick>{{"contribution", LightPick::Contribution},
                                             {"power", LightPick::Power},
                                             {"uniform", LightPick::Uniform}}))
        ->default_str("power");
    render
        ->add_option("--triangle-sampling", a.triangle_sampling,
                     "triangle lights: area (uniform by area) or spherical (uniform in solid "
                     "angle, Arvo 1995, where it is between 3e-4 and 6.22 sr, else by area)")
        ->check(CLI::IsMember({"spherical", "area"}))
        ->capture_default_str();
    render
        ->add_option("--sampler", a.sampler,
                     "independent: a hash per sample and dimension; sobol: Owen-scrambled "
                     "Sobol points per dimension group (Burley 2020)")
        ->transform(CLI::CheckedTransformer(std::map<std::string, Sampler>{
            {"independent", Sampler::Independent}, {"sobol", Sampler::Sobol}}))
        ->default_str("independent");
    render->add_option("--hemisphere", a.hemisphere, "Lambert sampling: cosine or uniform")
        ->check(CLI::IsMember({"cosine", "uniform"}))
        ->capture_default_str();
    render
        ->add_option("--clamp", a.clamp,
                     "firefly clamp: the longest contribution (RGB length) a light path adds; "
                     "inf: none")
        ->capture_default_str();
    render
        ->add_option("--precision", a.precision,
                     "the kernels' arithmetic: float, or double (the reference to measure the "
                     "float build's error against; needs a device with cl_khr_fp64)")
        ->check(CLI::IsMember({"float", "double"}))
        ->capture_default_str();
    render
        ->add_option("--sort", a.pipeline.sort,
                     "shade order: type or material (counting sort after extend, each shade "
                     "kernel over its range), none (each over the whole queue), auto (type when "
                     "the scene has 2 or more BRDF types, else none); never changes the image")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, SortMode>{{"auto", SortMode::Auto},
                                            {"none", SortMode::None},
                                            {"type", SortMode::Type},
                                            {"material", SortMode::Material}}))
        ->default_str("auto");
    render
        ->add_option("--kernels", a.pipeline.kernels,
                     "specialized: built for the scene's features; generic: every feature on "
                     "(for comparison); never changes the image")
        ->transform(CLI::CheckedTransformer(std::map<std::string, KernelMode>{
            {"specialized", KernelMode::Specialized}, {"generic", KernelMode::Generic}}))
        ->default_str("specialized");
    render
        ->add_option("--pipeline", a.pipeline.pipeline,
                     "wavefront: one kernel per stage with queues between them; megakernel: the "
                     "same code as one kernel per path, for comparison (no --sort); never "
                     "changes the image")
        ->transform(CLI::CheckedTransformer(std::map<std::string, Pipeline>{
            {"wavefront", Pipeline::Wavefront}, {"megakernel", Pipeline::Megakernel}}))
        ->default_str("wavefront");
    render->add_option("-D", a.defines, "name=value for a Mitsuba scene's $name (repeatable)");
    render->add_flag("--no-preview-light", a.no_preview_light, "no preview light for bare meshes");
}

void note_given_options(const CLI::App* cmd, RenderArgs& a) {
    a.spp_given = cmd->count("--spp") > 0;
    a.depth_given = cmd->count("--max-depth") > 0;
    a.seed_given = cmd->count("--seed") > 0;
}

RenderOptions make_render_options(const RenderArgs& a, const Scene& scene) {
    if (a.max_depth == 0 || a.max_depth < -1)
        throw Error("--max-depth must be -1 (unlimited) or >= 1");
    RenderOptions o;
    o.width = a.width;
    o.height = a.height;
    // The scene file's settings (Mitsuba's sampler and integrator) unless given here.
    o.spp = !a.spp_given && scene.spp ? scene.spp : a.spp;
    if (!a.samples.empty()) {
        if (a.spp_given) throw Error("--samples and --spp: give one of them");
        parse_samples(a.samples, o.first_sample, o.spp);
    }
    o.integrator.max_depth = a.max_depth < 0 ? UINT32_MAX : static_cast<uint32_t>(a.max_depth);
    if (!a.depth_given && scene.max_depth) o.integrator.max_depth = scene.max_depth;
    if (scene.rr_depth) o.integrator.rr_depth = scene.rr_depth;
    if (a.rr_depth >= 0) o.integrator.rr_depth = static_cast<uint32_t>(a.rr_depth);
    o.integrator.seed =
        !a.seed_given && scene.seed >= 0 ? static_cast<uint32_t>(scene.seed) : a.seed;
    o.paths = a.paths;
    o.memory_budget = static_cast<size_t>(a.memory_mb * 1048576.0);
    o.time_limit = a.time_limit;
    o.checkpoint_seconds = a.checkpoint;
    o.pipeline = a.pipeline;
    o.integrator.estimator = a.estimator;
    o.integrator.light_pick = a.light_pick;
    o.integrator.uniform_hemisphere = a.hemisphere == "uniform";
    o.integrator.sampler = a.sampler;
    o.integrator.spherical_triangles = a.triangle_sampling == "spherical";
    char* end = nullptr;
    float c = std::strtof(a.clamp.c_str(), &end);
    if (end == a.clamp.c_str() || *end || std::isnan(c) || !(c > 0.0f))
        throw Error("--clamp " + a.clamp + ": a positive number or inf expected");
    o.integrator.clamp = c;
    o.integrator.precision = a.precision == "double" ? Precision::Double : Precision::Float;
    return o;
}

Metadata render_identity(const RenderArgs& a, const RenderOptions& o, int width, int height) {
    std::string defines;
    for (const auto& [k, v] : parse_defines(a.defines)) defines += k + "=" + v + ";";
    const IntegratorSettings& s = o.integrator;
    return {{"tide:scene_hash", scene_hash(a.scene)},
            {"tide:size", std::to_string(width) + "x" + std::to_string(height)},
            {"tide:seed", std::to_string(s.seed)},
            {"tide:max_depth", s.max_depth == UINT32_MAX ? "-1" : std::to_string(s.max_depth)},
            {"tide:rr_depth", std::to_string(s.rr_depth)},
            {"tide:estimator", estimator_name(s.estimator)},
            {"tide:light_pick", light_pick_name(s.light_pick)},
            {"tide:hemisphere", s.uniform_hemisphere ? "uniform" : "cosine"},
            {"tide:sampler", s.sampler == Sampler::Sobol ? "sobol" : "independent"},
            {"tide:triangle_sampling", s.spherical_triangles ? "spherical" : "area"},
            {"tide:clamp", a.clamp},
            {"tide:precision", precision_name(s.precision)},
            {"tide:defines", defines.empty() ? "none" : defines}};
}
}  // namespace tide::app
