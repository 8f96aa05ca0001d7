// The options of `tide render`, shared with `tide batch` (whose jobs give the same options):
// one table declares each option (render_option_table): its command-line definition, its
// conversion into RenderOptions for a loaded scene and, for an option that changes the image,
// its metadata attribute in the render identity.
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "render/image_io.h"
#include "render/render.h"
#include "scene/scene.h"

namespace tide::app {
struct RenderArgs {
    std::string scene = "cornell";
    std::vector<std::string> outputs;
    std::string device;
    int width = 0, height = 0;
    uint32_t spp = 16;
    std::string samples;  // --samples A:B
    int max_depth = 16;
    uint32_t seed = 0;
    double time_limit = 0.0;
    size_t paths = 0;
    double memory_mb = 0.0;  // --memory; 0: from the device
    bool quiet = false;
    std::vector<std::string> defines;  // -D name=value for Mitsuba $name parameters
    Estimator estimator = Estimator::Mis;
    LightPick light_pick = LightPick::Power;
    std::string hemisphere = "cosine";
    Sampler sampler = Sampler::Independent;
    std::string triangle_sampling = "area";
    std::string shading_normals = "auto";  // --shading-normals: auto (the scene's), mitsuba, tide
    std::string clamp = "inf";
    std::string precision = "float";
    int rr_depth = -1;  // -1: the scene's, else 5
    PipelineSettings pipeline;
    double checkpoint = 0.0;  // --checkpoint SECONDS
    std::string resume;       // --resume FILE
    bool spp_given = false, depth_given = false, seed_given = false;

    // --no-preview-light: a bare OBJ/PLY mesh without an emitter renders black instead of in
    // the preview light (scene/preview.h).
    bool no_preview_light = false;
};

// What a render option does to the image.
enum class Effect {
    Image,    // changes what the samples add: in the render identity
    Samples,  // which samples are rendered (tide:sample_ranges records them, merge joins them)
    Never,    // how, where to or how loudly it renders: never changes the image
};

// What an identity attribute's value is formatted from: the arguments, the options resolved
// for the scene (make_render_options) and the image size.
struct ResolvedRender {
    const RenderArgs& args;
    const RenderOptions& options;
    int width, height;
};

// One render option. Adding one: its field in RenderArgs (and where it goes in RenderOptions
// or IntegratorSettings), and its entry in render_args.cpp's table; --help, make_render_options,
// the render identity (so merge's and --resume's checks) and the tests of the table
// (tests/options_test.cpp) follow from the entry. An option with named values takes them from
// one EnumName table (render/enum_names.h) beside its enum, which printing uses too.
struct RenderOption {
    const char* flag;  // CLI11's names: "--estimator", "--quiet,-q", "scene" (positional), "-D"
    const char* help;
    Effect effect;
    // Effect::Image: its metadata key tide:<attribute> in the render identity, which merge and
    // --resume compare; options resolved into one value share it (--width, --height: size).
    // Null for the other options.
    const char* attribute;
    // A valid value other than the default ("": a flag without a value), for the tests.
    const char* example;
    // Adds the option to `cmd`, parsed into `a`, with its check (a number's range: an
    // Accepted, app/option_values.h) and the default --help shows.
    CLI::Option* (*add)(CLI::App* cmd, RenderArgs& a, const RenderOption& self);
    // Sets what the option decides in `o` from `a` and the scene's own settings (Mitsuba's
    // sampler and integrator); throws tide::Error on a bad value. Null: nothing to set.
    void (*apply)(const RenderArgs& a, const Scene& scene, RenderOptions& o);
    // The attribute's value (null without an attribute).
    std::string (*value)(const ResolvedRender& r);
};

// Every render option in the order --help lists them (and make_render_options applies them).
const std::vector<RenderOption>& render_option_table();

// Adds the render options to `cmd` (the scene positional and everything but --device).
void add_render_options(CLI::App* cmd, RenderArgs& a);
// After parsing: records which options were given (the scene's own settings apply otherwise).
void note_given_options(const CLI::App* cmd, RenderArgs& a);

// What the options decide in the scene itself, before prepare_scene: --shading-normals, the
// rule the kernels are built with (Scene::normal_rule). render_to_files calls it after loading.
void apply_scene_options(const RenderArgs& a, Scene& scene);

// The options for `scene` (loaded from a.scene): the scene file's settings (sampler,
// integrator) unless given on the command line. Throws tide::Error on bad values.
RenderOptions make_render_options(const RenderArgs& a, const Scene& scene);

// What must agree for partial renders to merge or resume: the scene (its file's hash), the
// image size and every option that changes the image, in table order. Metadata keys tide:*.
Metadata render_identity(const RenderArgs& a, const RenderOptions& o, int width, int height);
// The keys of render_identity, in its order.
std::vector<std::string> render_identity_keys();
}  // namespace tide::app
