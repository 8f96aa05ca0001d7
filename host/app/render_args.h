// The options of `tide render`, shared with `tide batch` (whose jobs give the same options):
// their command-line definitions, and their conversion into RenderOptions for a loaded scene.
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
    std::string clamp = "inf";
    std::string precision = "float";
    int rr_depth = -1;  // -1: the scene's, else 5
    PipelineSettings pipeline;
    double checkpoint = 0.0;  // --checkpoint SECONDS
    std::string resume;       // --resume FILE
    bool spp_given = false, depth_given = false, seed_given = false;

    // --no-preview-light: a bare OBJ/PLY mesh without an emitter renders black instead of in
    // the preview light (scene/preview.h; issue 19).
    bool no_preview_light = false;
};

// Adds the render options to `cmd` (the scene positional and everything but --device).
void add_render_options(CLI::App* cmd, RenderArgs& a);
// After parsing: records which options were given (the scene's own settings apply otherwise).
void note_given_options(const CLI::App* cmd, RenderArgs& a);

// The options for `scene` (loaded from a.scene): the scene file's settings (sampler,
// integrator) unless given on the command line. Throws tide::Error on bad values.
RenderOptions make_render_options(const RenderArgs& a, const Scene& scene);

// What must agree for partial renders to merge or resume: the scene (its file's hash), the
// image size and every option that changes the image. Metadata keys tide:*.
Metadata render_identity(const RenderArgs& a, const RenderOptions& o, int width, int height);
}  // namespace tide::app
