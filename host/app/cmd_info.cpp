// `tide info SCENE`: what a scene holds and what its kernels are built with; `tide devices`;
// `tide plugins`: the Mitsuba plugins and parameters the scene reader takes.
#include <cstdio>

#include "app/commands.h"
#include "cl/device.h"
#include "cl/stage.h"
#include "error.h"
#include "scene/device_scene.h"
#include "scene/mitsuba_plugins.h"
#include "scene/scene.h"

namespace tide::app {
namespace {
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
        "lights: %u (%u emissive triangles, %u emissive spheres, %u point, %u spot, %u "
        "directional, %u projector, %u environment)\n",
        d.lights.count, d.lights_of_kind[TIDE_LIGHT_TRIANGLE], d.lights_of_kind[TIDE_LIGHT_SPHERE],
        d.lights_of_kind[TIDE_LIGHT_POINT], d.lights_of_kind[TIDE_LIGHT_SPOT],
        d.lights_of_kind[TIDE_LIGHT_DIRECTIONAL], d.lights_of_kind[TIDE_LIGHT_PROJECTOR],
        d.lights_of_kind[TIDE_LIGHT_ENV]);
    for (size_t i = 0; i < scene.textures.size(); ++i) {
        const SceneTexture& t = scene.textures[i];
        if (t.kind == SceneTexture::Bitmap)
            std::printf("texture %zu: bitmap %s, %dx%d\n", i, t.name.c_str(), t.width, t.height);
        else
            std::printf("texture %zu: checkerboard %s\n", i, t.name.c_str());
    }
    std::printf("features: %s\n", d.feature_list().c_str());
    std::vector<int> count(TIDE_BRDF_TYPES, 0);
    int blends = 0;  // never shaded: their components are counted (kernels/shared/blend.h)
    for (const SceneMaterial& m : scene.materials) m.is_blend() ? ++blends : count[m.type]++;
    std::printf("materials by type:");
    for (uint32_t t = 0; t < TIDE_BRDF_TYPES; ++t)
        if (count[t]) std::printf(" %s %d", brdf_name(t), count[t]);
    if (blends) std::printf(" (and %d blends of them)", blends);
    std::printf("\nshade kernels:");
    for (uint32_t t : d.brdf_types) std::printf(" %s", stage_name(shade_stage(t)));
    std::printf("\nbuild options: %s\n", d.build_options().c_str());
    std::printf(
        "BVH: %zu nodes of %d children, depth %d (binary %d), %d stack entries, built in "
        "%.3f s\n",
        d.bvh.nodes.size(), TIDE_BVH_WIDTH, d.bvh.depth, d.bvh.binary_depth, d.bvh.stack,
        d.build_seconds);
    if (!scene.instances.empty())  // a two-level BVH (docs/architecture.md, "Instances")
        std::printf("instances: %zu of %zu groups, each group's primitives stored once\n",
                    scene.instances.size(), scene.groups.size());
    if (scene.camera.ortho_half_width > 0.0f)
        std::printf("camera: %dx%d default, orthographic, %.4g units wide\n", scene.width,
                    scene.height, 2.0 * scene.camera.ortho_half_width);
    else
        std::printf("camera: %dx%d default, vertical fov %.2f degrees\n", scene.width, scene.height,
                    scene.camera.vfov_deg);
    return 0;
}
}  // namespace

Command add_devices_command(CLI::App& app) {
    CLI::App* devices = app.add_subcommand("devices", "list OpenCL platforms and devices");
    return {devices, run_devices};
}

Command add_plugins_command(CLI::App& app) {
    CLI::App* plugins = app.add_subcommand(
        "plugins", "the Mitsuba 3 plugins and parameters Tide reads (the README's list)");
    return {plugins, [] {
                std::fputs(plugins_markdown().c_str(), stdout);
                return 0;
            }};
}

Command add_info_command(CLI::App& app) {
    struct Args {
        std::string scene = "cornell";
        std::vector<std::string> defines;
    };
    auto a = std::make_shared<Args>();
    CLI::App* info = app.add_subcommand("info",
                                        "what a scene holds: triangles, materials, lights, "
                                        "kernel features, BVH");
    info->add_option("scene", a->scene, "scene file or built-in name")->capture_default_str();
    info->add_option("-D", a->defines, "name=value for a Mitsuba scene's $name (repeatable)");
    return {info, [a] { return run_info(a->scene, a->defines); }};
}
}  // namespace tide::app
