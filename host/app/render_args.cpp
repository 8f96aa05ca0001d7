#include "app/render_args.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "app/commands.h"
#include "app/option_values.h"
#include "error.h"
#include "render/enum_names.h"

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
    if (!ok)
        throw Error(
            value_error("--samples", "A:B, sample indices with 0 <= A < B <= 4294967295", s));
    first = static_cast<uint32_t>(a);
    count = static_cast<uint32_t>(b - a);
}

// What the numeric options accept. Image sizes: render() takes up to 2^28 pixels, 16384^2.
const Accepted kImageSize = Accepted::whole(1, 16384);
const Accepted kSpp = Accepted::whole(1, UINT32_MAX);
const Accepted kSeed = Accepted::whole(0, UINT32_MAX);
const Accepted kDepth = Accepted::whole(1, INT32_MAX).or_word("-1", "unlimited");
const Accepted kRrDepth = Accepted::whole(0, INT32_MAX);
const Accepted kSeconds = Accepted::at_least(0.0, "seconds");
const Accepted kPositiveSeconds = Accepted::above(0.0, "seconds");
const Accepted kPaths = Accepted::whole(1, UINT32_MAX);  // pool_paths' limit
const Accepted kMemory = Accepted::number(0.0, 1048576.0 * 1024.0, "MiB", true);  // to 1 PiB
const Accepted kClamp = Accepted::above(0.0).or_word("inf", "no clamp");

// A positive number or inf (checked while parsing: kClamp).
float parse_clamp(const std::string& s) {
    char* end = nullptr;
    float c = std::strtof(s.c_str(), &end);
    if (end == s.c_str() || *end || std::isnan(c) || !(c > 0.0f))
        throw Error(kClamp.error("--clamp", s));
    return c;
}

// The kinds of option definition the table uses. plain: parsed by CLI11 into `v`.
// numeric: parsed into `v` when `accepted` takes it (option_values.h says how it refuses).
// enumerated: one of an enum's names (its table), parsed into the enum.
// named: one of the names of a table, kept as given (make_render_options converts it).
template <class T>
CLI::Option* plain(CLI::App* c, const RenderOption& self, T& v) {
    return c->add_option(self.flag, v, self.help);
}
template <class T>
CLI::Option* numeric(CLI::App* c, const RenderOption& self, T& v, const Accepted& accepted) {
    return accept(plain(c, self, v), accepted);
}
template <class E, size_t N>
CLI::Option* enumerated(CLI::App* c, const RenderOption& self, E& v,
                        const EnumName<E> (&names)[N]) {
    return c->add_option(self.flag, v, self.help)
        ->transform(CLI::CheckedTransformer(name_map(names)))
        ->default_str(name_of(names, v));
}
template <class T, size_t N>
CLI::Option* named(CLI::App* c, const RenderOption& self, std::string& v,
                   const EnumName<T> (&names)[N]) {
    return c->add_option(self.flag, v, self.help)
        ->check(CLI::IsMember(names_of(names)))
        ->capture_default_str();
}
// The value of a name that IsMember has accepted.
template <class T, size_t N>
T named_value(const EnumName<T> (&names)[N], const std::string& name) {
    std::optional<T> v = value_of(names, name);
    if (!v) throw Error("unknown value " + name);  // not reached: IsMember checked it
    return *v;
}

std::string image_size(const ResolvedRender& r) {
    return std::to_string(r.width) + "x" + std::to_string(r.height);
}

// --shading-normals: a rule (scene/scene.h), or auto for the scene's own.
constexpr EnumName<NormalRule> kNormalRuleNames[] = {{NormalRule::Mitsuba, "mitsuba"},
                                                     {NormalRule::Tide, "tide"}};
std::vector<std::string> shading_normals_values() {
    std::vector<std::string> v = {"auto"};
    for (const std::string& n : names_of(kNormalRuleNames)) v.push_back(n);
    return v;
}

using Args = RenderArgs;
using Opts = RenderOptions;
using Self = RenderOption;
using R = ResolvedRender;
constexpr auto kImage = Effect::Image, kSamples = Effect::Samples, kNever = Effect::Never;

// Each entry: flag, help, effect, attribute, example; add, apply, value.
const std::vector<RenderOption> kTable = {
    {"scene", "scene file or built-in name (cornell, furnace, gallery)", kImage, "scene_hash",
     "gallery",
     [](CLI::App* c, Args& a, const Self& s) {
         return plain(c, s, a.scene)->capture_default_str();
     },
     nullptr,  // loaded by the caller (load_scene)
     [](const R& r) { return scene_hash(r.args.scene); }},
    {"--spp", "samples per pixel", kSamples, nullptr, "4",
     [](CLI::App* c, Args& a, const Self& s) {
         return numeric(c, s, a.spp, kSpp)->capture_default_str();
     },
     [](const Args& a, const Scene& scene, Opts& o) {
         o.spp = !a.spp_given && scene.spp ? scene.spp : a.spp;
     },
     nullptr},
    {"--samples",
     "A:B renders exactly sample indices [A, B) of every pixel (for merging partial renders "
     "with tide merge); instead of --spp",
     kSamples, nullptr, "0:4",
     [](CLI::App* c, Args& a, const Self& s) { return plain(c, s, a.samples); },
     [](const Args& a, const Scene&, Opts& o) {  // after --spp
         if (a.samples.empty()) return;
         if (a.spp_given) throw Error("--samples and --spp: give one of them");
         parse_samples(a.samples, o.first_sample, o.spp);
     },
     nullptr},
    {"--width", "image width (default: the scene's)", kImage, "size", "64",
     [](CLI::App* c, Args& a, const Self& s) { return numeric(c, s, a.width, kImageSize); },
     [](const Args& a, const Scene&, Opts& o) { o.width = a.width; }, image_size},
    {"--height", "image height (default: the scene's)", kImage, "size", "48",
     [](CLI::App* c, Args& a, const Self& s) { return numeric(c, s, a.height, kImageSize); },
     [](const Args& a, const Scene&, Opts& o) { o.height = a.height; }, image_size},
    {"--max-depth",
     "longest path in vertices after the camera, as Mitsuba's max_depth (1: emitters only, 2: "
     "direct light, -1: unlimited)",
     kImage, "max_depth", "4",
     [](CLI::App* c, Args& a, const Self& s) {
         return numeric(c, s, a.max_depth, kDepth)->capture_default_str();
     },
     [](const Args& a, const Scene& scene, Opts& o) {
         o.integrator.max_depth = a.max_depth < 0 ? UINT32_MAX : static_cast<uint32_t>(a.max_depth);
         if (!a.depth_given && scene.max_depth) o.integrator.max_depth = scene.max_depth;
     },
     [](const R& r) {
         uint32_t d = r.options.integrator.max_depth;
         return d == UINT32_MAX ? std::string("-1") : std::to_string(d);
     }},
    {"--seed", "random seed", kImage, "seed", "7",
     [](CLI::App* c, Args& a, const Self& s) {
         return numeric(c, s, a.seed, kSeed)->capture_default_str();
     },
     [](const Args& a, const Scene& scene, Opts& o) {
         o.integrator.seed =
             !a.seed_given && scene.seed >= 0 ? static_cast<uint32_t>(scene.seed) : a.seed;
     },
     [](const R& r) { return std::to_string(r.options.integrator.seed); }},
    {"--rr-depth", "depth from which Russian roulette applies (default: the scene's, else 5)",
     kImage, "rr_depth", "3",
     [](CLI::App* c, Args& a, const Self& s) { return numeric(c, s, a.rr_depth, kRrDepth); },
     [](const Args& a, const Scene& scene, Opts& o) {
         if (scene.rr_depth) o.integrator.rr_depth = scene.rr_depth;
         if (a.rr_depth >= 0) o.integrator.rr_depth = static_cast<uint32_t>(a.rr_depth);
     },
     [](const R& r) { return std::to_string(r.options.integrator.rr_depth); }},
    {"--out",
     "output image, format from the extension (.exr keeps float radiance, the exact film sums "
     "and metadata); repeatable",
     kNever, nullptr, "x.exr",
     [](CLI::App* c, Args& a, const Self& s) { return plain(c, s, a.outputs); }, nullptr, nullptr},
    {"--time-limit", "stop after this many seconds (0: no limit)", kSamples, nullptr, "1",
     [](CLI::App* c, Args& a, const Self& s) { return numeric(c, s, a.time_limit, kSeconds); },
     [](const Args& a, const Scene&, Opts& o) { o.time_limit = a.time_limit; }, nullptr},
    {"--paths", "paths in flight (default: sized from device memory)", kNever, nullptr, "1000",
     [](CLI::App* c, Args& a, const Self& s) { return numeric(c, s, a.paths, kPaths); },
     [](const Args& a, const Scene&, Opts& o) { o.paths = a.paths; }, nullptr},
    {"--memory",
     "device memory budget in MiB for the scene, film, path pool and queues (default: from the "
     "device)",
     kNever, nullptr, "100",
     [](CLI::App* c, Args& a, const Self& s) { return numeric(c, s, a.memory_mb, kMemory); },
     [](const Args& a, const Scene&, Opts& o) {
         o.memory_budget = static_cast<size_t>(a.memory_mb * 1048576.0);
     },
     nullptr},
    {"--checkpoint",
     "every this many seconds, write the outputs so far (marked partial; an .exr output can be "
     "resumed)",
     kNever, nullptr, "5",
     [](CLI::App* c, Args& a, const Self& s) {
         return numeric(c, s, a.checkpoint, kPositiveSeconds);
     },
     [](const Args& a, const Scene&, Opts& o) { o.checkpoint_seconds = a.checkpoint; }, nullptr},
    {"--resume",
     "continue the render of this partial .exr (a checkpoint or an interrupted render) to the "
     "requested samples",
     kSamples, nullptr, "part.exr",
     [](CLI::App* c, Args& a, const Self& s) { return plain(c, s, a.resume); },
     nullptr,  // read by render_to_files, which checks the file's identity
     nullptr},
    {"--quiet,-q", "print nothing but errors", kNever, nullptr, "",
     [](CLI::App* c, Args& a, const Self& s) { return c->add_flag(s.flag, a.quiet, s.help); },
     nullptr, nullptr},
    {"--estimator", "mis: next-event estimation and BRDF sampling by MIS; nee or bsdf alone",
     kImage, "estimator", "nee",
     [](CLI::App* c, Args& a, const Self& s) {
         return enumerated(c, s, a.estimator, kEstimatorNames);
     },
     [](const Args& a, const Scene&, Opts& o) { o.integrator.estimator = a.estimator; },
     [](const R& r) -> std::string { return enum_name(r.options.integrator.estimator); }},
    {"--light-pick",
     "next-event light choice: by potential contribution at the shading point (every light up "
     "to 64, else through a light BVH), by power, or uniform",
     kImage, "light_pick", "uniform",
     [](CLI::App* c, Args& a, const Self& s) {
         return enumerated(c, s, a.light_pick, kLightPickNames);
     },
     [](const Args& a, const Scene&, Opts& o) { o.integrator.light_pick = a.light_pick; },
     [](const R& r) -> std::string { return enum_name(r.options.integrator.light_pick); }},
    {"--triangle-sampling",
     "triangle lights: area (uniform by area) or spherical (uniform in solid angle, Arvo 1995, "
     "where it is between 3e-4 and 6.22 sr, else by area)",
     kImage, "triangle_sampling", "spherical",
     [](CLI::App* c, Args& a, const Self& s) {
         return named(c, s, a.triangle_sampling, kTriangleSamplingNames);
     },
     [](const Args& a, const Scene&, Opts& o) {
         o.integrator.spherical_triangles =
             named_value(kTriangleSamplingNames, a.triangle_sampling);
     },
     [](const R& r) -> std::string {
         return name_of(kTriangleSamplingNames, r.options.integrator.spherical_triangles);
     }},
    {"--sampler",
     "independent: a hash per sample and dimension; sobol: Owen-scrambled Sobol points per "
     "dimension group (Burley 2020)",
     kImage, "sampler", "sobol",
     [](CLI::App* c, Args& a, const Self& s) { return enumerated(c, s, a.sampler, kSamplerNames); },
     [](const Args& a, const Scene&, Opts& o) { o.integrator.sampler = a.sampler; },
     [](const R& r) -> std::string { return enum_name(r.options.integrator.sampler); }},
    {"--hemisphere", "Lambert sampling: cosine or uniform", kImage, "hemisphere", "uniform",
     [](CLI::App* c, Args& a, const Self& s) {
         return named(c, s, a.hemisphere, kHemisphereNames);
     },
     [](const Args& a, const Scene&, Opts& o) {
         o.integrator.uniform_hemisphere = named_value(kHemisphereNames, a.hemisphere);
     },
     [](const R& r) -> std::string {
         return name_of(kHemisphereNames, r.options.integrator.uniform_hemisphere);
     }},
    {"--shading-normals",
     "how interpolated normals shade: mitsuba (the shading frame alone, as Mitsuba 3), tide (the "
     "geometric normal where the viewer is below the shading horizon, directions only on the "
     "geometric side), auto (mitsuba for Mitsuba XML scenes, tide for OBJ/PLY files and the "
     "built-ins); scenes without vertex normals render the same with either",
     kImage, "shading_normals", "tide",
     [](CLI::App* c, Args& a, const Self& s) {
         return c->add_option(s.flag, a.shading_normals, s.help)
             ->check(CLI::IsMember(shading_normals_values()))
             ->capture_default_str();
     },
     nullptr,  // decides the scene's rule: apply_scene_options
     [](const R& r) { return r.args.shading_normals; }},  // with the scene's hash: the rule
    {"--clamp", "firefly clamp: the longest contribution (RGB length) a light path adds; inf: none",
     kImage, "clamp", "10",
     [](CLI::App* c, Args& a, const Self& s) {
         return numeric(c, s, a.clamp, kClamp)->capture_default_str();
     },
     [](const Args& a, const Scene&, Opts& o) { o.integrator.clamp = parse_clamp(a.clamp); },
     [](const R& r) { return r.args.clamp; }},  // as given: "10" and "1e1" do not merge
    {"--precision",
     "the kernels' arithmetic: float, or double (the reference to measure the float build's "
     "error against; needs a device with cl_khr_fp64)",
     kImage, "precision", "double",
     [](CLI::App* c, Args& a, const Self& s) { return named(c, s, a.precision, kPrecisionNames); },
     [](const Args& a, const Scene&, Opts& o) {
         o.integrator.precision = named_value(kPrecisionNames, a.precision);
     },
     [](const R& r) -> std::string { return enum_name(r.options.integrator.precision); }},
    {"--sort",
     "shade order: type or material (counting sort after extend, each shade kernel over its "
     "range; escaped paths in their own stage), none (each over the whole queue), auto (type "
     "when the scene has 2 or more BRDF types or an environment, else none); never changes the "
     "image",
     kNever, nullptr, "type",
     [](CLI::App* c, Args& a, const Self& s) {
         return enumerated(c, s, a.pipeline.sort, kSortModeNames);
     },
     [](const Args& a, const Scene&, Opts& o) { o.pipeline.sort = a.pipeline.sort; }, nullptr},
    {"--kernels",
     "specialized: built for the scene's features; generic: every feature on (for comparison); "
     "never changes the image",
     kNever, nullptr, "generic",
     [](CLI::App* c, Args& a, const Self& s) {
         return enumerated(c, s, a.pipeline.kernels, kKernelModeNames);
     },
     [](const Args& a, const Scene&, Opts& o) { o.pipeline.kernels = a.pipeline.kernels; },
     nullptr},
    {"--pipeline",
     "wavefront: one kernel per stage with queues between them; megakernel: the same code as "
     "one kernel per path, for comparison (no --sort); never changes the image",
     kNever, nullptr, "megakernel",
     [](CLI::App* c, Args& a, const Self& s) {
         return enumerated(c, s, a.pipeline.pipeline, kPipelineNames);
     },
     [](const Args& a, const Scene&, Opts& o) { o.pipeline.pipeline = a.pipeline.pipeline; },
     nullptr},
    {"-D", "name=value for a Mitsuba scene's $name (repeatable)", kImage, "defines", "k=v",
     [](CLI::App* c, Args& a, const Self& s) { return plain(c, s, a.defines); },
     nullptr,  // given to load_scene by the caller
     [](const R& r) {
         std::string defines;
         for (const auto& [k, v] : parse_defines(r.args.defines)) defines += k + "=" + v + ";";
         return defines.empty() ? std::string("none") : defines;
     }},
    {"--no-preview-light",
     "a bare OBJ/PLY mesh without an emitter renders black instead of in the preview light (a "
     "uniform white environment, scene/preview.h)",
     kImage, "preview_light", "",
     [](CLI::App* c, Args& a, const Self& s) {
         return c->add_flag(s.flag, a.no_preview_light, s.help);
     },
     nullptr,  // render_to_files adds the light to the scene (add_preview_light)
     [](const R& r) { return std::string(r.args.no_preview_light ? "off" : "auto"); }},
};
}  // namespace

const std::vector<RenderOption>& render_option_table() {
    return kTable;
}

void add_render_options(CLI::App* cmd, RenderArgs& a) {
    for (const RenderOption& o : kTable) o.add(cmd, a, o);
}

void note_given_options(const CLI::App* cmd, RenderArgs& a) {
    a.spp_given = cmd->count("--spp") > 0;
    a.depth_given = cmd->count("--max-depth") > 0;
    a.seed_given = cmd->count("--seed") > 0;
}

void apply_scene_options(const RenderArgs& a, Scene& scene) {
    if (a.shading_normals != "auto")
        scene.normal_rule = named_value(kNormalRuleNames, a.shading_normals);
}

RenderOptions make_render_options(const RenderArgs& a, const Scene& scene) {
    RenderOptions o;
    for (const RenderOption& opt : kTable)
        if (opt.apply) opt.apply(a, scene, o);
    return o;
}

Metadata render_identity(const RenderArgs& a, const RenderOptions& o, int width, int height) {
    const ResolvedRender r{a, o, width, height};
    Metadata md;
    for (const RenderOption& opt : kTable) {
        if (!opt.attribute) continue;
        const std::string key = std::string("tide:") + opt.attribute;
        if (std::none_of(md.begin(), md.end(), [&](const auto& kv) { return kv.first == key; }))
            md.emplace_back(key, opt.value(r));
    }
    return md;
}

std::vector<std::string> render_identity_keys() {
    std::vector<std::string> keys;
    for (const RenderOption& opt : kTable)
        if (opt.attribute) {
            const std::string key = std::string("tide:") + opt.attribute;
            if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
        }
    return keys;
}
}  // namespace tide::app
