// tide_sort_bench: what sorting by shading key and kernel specialization buy, measured side by
// side in one run on procedural scenes with 1, 4 and 16 materials whose BRDF types cycle
// through all eight (16: every type twice). For each sort mode (none, type, material) and
// each kernel build (specialized, generic): the program build with empty kernel caches (Tide's
// and PoCL's, both private to this run) and from Tide's cache, samples/s (the best of --rounds
// renders without profiling) and milliseconds per bounce of each stage group (a profiled
// render).
// The default sort (default_sort in host/render/sort_keys.cpp) follows from this table.
// Usage: tide_sort_bench [--width W] [--height H] [--spp N] [--device SPEC] [--rounds R]
//                        [--materials 1,4,16]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "cl/device.h"
#include "error.h"
#include "render/render.h"
#include "scene/device_scene.h"
#include "scene/materials.h"
#include "scene/scene.h"

using namespace tide;
namespace fs = std::filesystem;

namespace {
// Material m of the bench: BRDF type m % 8, its parameters varied by m / 8.
SceneMaterial bench_material(uint32_t m) {
    const float v = 0.2f + 0.5f * static_cast<float>((m / 8) % 2);
    const glm::vec3 kd(0.7f, v, 0.2f);
    const std::string name = "m" + std::to_string(m);
    switch (m % 8) {
        case 0:
            return lambert(name, kd);
        case 1:
            return mirror(name);
        case 2:
            return dielectric(name, 1.5f + 0.2f * v);
        case 3:
            return phong(name, kd * 0.5f, glm::vec3(0.4f), 20.0f + 100.0f * v);
        case 4:
            return blinn_phong(name, metal("gold"), 50.0f + 500.0f * v);
        case 5:
            return rough_conductor(name, metal("copper"), 0.1f + v * 0.2f, 0.15f);
        case 6:
            return plastic(name, kd, 1.5f);
        default:
            return rough_plastic(name, kd, 1.5f, 0.1f + 0.2f * v);
    }
}

// A floor of material 0 under one area light, and 8 x 4 spheres of materials i % count.
Scene bench_scene(uint32_t count) {
    Scene s;
    s.name = std::to_string(count) + " materials";
    std::vector<uint32_t> mats;
    for (uint32_t m = 0; m < count; ++m) mats.push_back(s.add_material(bench_material(m)));
    uint32_t light = s.add_material(lambert("light", glm::vec3(0.0f), glm::vec3(6.0f)));
    using glm::vec3;
    s.add_quad(vec3(-10, 0, -10), vec3(-10, 0, 10), vec3(10, 0, 10), vec3(10, 0, -10), mats[0]);
    s.add_quad(vec3(-4, 8, -4), vec3(4, 8, -4), vec3(4, 8, 4), vec3(-4, 8, 4), light);
    for (int i = 0; i < 32; ++i) {
        float x = -5.25f + 1.5f * (i % 8), z = -2.25f + 1.5f * (i / 8);
        s.spheres.push_back({vec3(x, 0.65f, z), 0.65f, mats[i % count]});
    }
    s.camera.position = vec3(0, 5.0f, -11.0f);
    s.camera.target = vec3(0, 0.5f, 0);
    s.camera.vfov_deg = 40.0f;
    return s;
}

// Empties both kernel caches. PoCL keeps its temporary file at the top of its cache directory
// (removing the directory breaks later builds), so only its program directories go.
void clear_caches(const fs::path& pocl, const fs::path& tide) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(pocl, ec))
        if (e.is_directory()) fs::remove_all(e.path(), ec);
    fs::remove_all(tide, ec);
}

struct Row {
    std::string config;
    double cold = 0, cached = 0, samples_per_s = 0;
    bool hit = false;
    double ms[5] = {0, 0, 0, 0, 0};  // extend, sort, shade, compact, connect per bounce
};

// Stage seconds of a profiled render, by group, in ms per bounce.
void stage_ms(const StageStats& st, double out[5]) {
    StageStats::Row t = st.total();
    double bounces = std::max<size_t>(1, st.bounce.size());
    for (int i = 0; i < kStageCount; ++i) {
        Stage s = stage_at(i);
        int g = s == Stage::Extend                      ? 0
                : is_sort_stage(s)                      ? 1
                : is_shade_stage(s) || s == Stage::Miss ? 2
                : s == Stage::Compact                   ? 3
                : s == Stage::Connect                   ? 4
                                                        : -1;
        if (g >= 0) out[g] += t.seconds[i] * 1e3 / bounces;
    }
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"tide_sort_bench: sort modes and kernel specialization, side by side"};
    int width = 256, height = 256;
    uint32_t spp = 4;
    std::string device_spec;
    std::vector<uint32_t> counts = {1, 4, 16};
    int rounds = 3;  // samples/s: the best of this many renders per configuration
    app.add_option("--width", width)->capture_default_str();
    app.add_option("--height", height)->capture_default_str();
    app.add_option("--spp", spp)->capture_default_str();
    app.add_option("--device", device_spec);
    app.add_option("--rounds", rounds)->capture_default_str();
    app.add_option("--materials", counts)->delimiter(',')->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    // Private caches, set before OpenCL starts (PoCL reads POCL_CACHE_DIR once).
    const fs::path tmp =
        fs::temp_directory_path() / ("tide_sort_bench_" + std::to_string(getpid()));
    const fs::path pocl_cache = tmp / "pocl", tide_cache = tmp / "tide";
    ::setenv("POCL_CACHE_DIR", pocl_cache.c_str(), 1);
    ::setenv("TIDE_CACHE_DIR", tide_cache.c_str(), 1);
    try {
        DeviceInfo dev = select_device(device_spec);
        std::printf("tide_sort_bench: %dx%d, %u spp, device %s\n", width, height, spp,
                    dev.name.c_str());
        for (uint32_t count : counts) {
            Scene scene = bench_scene(count);
            DeviceScene ds = prepare_scene(scene);
            std::printf("\nscene: %u materials, %zu BRDF types; default sort: %s\n", count,
                        ds.brdf_types.size(), enum_name(default_sort(ds)));
            std::printf("%-22s %9s %9s %11s | ms/bounce %7s %7s %7s %7s %7s\n", "config", "cold s",
                        "cached s", "samples/s", "extend", "sort", "shade", "compact", "connect");
            // Builds first, then the timed renders in rounds over all configurations, so
            // that a change in the machine's load (it is shared) hits every one alike.
            std::vector<Row> rows;
            std::vector<RenderOptions> opts;
            for (KernelMode k : {KernelMode::Specialized, KernelMode::Generic})
                for (SortMode m : {SortMode::None, SortMode::Type, SortMode::Material}) {
                    RenderOptions o;
                    o.width = width;
                    o.height = height;
                    o.spp = 1;
                    o.pipeline = {m, k};
                    Row r;
                    r.config = std::string(enum_name(k)) + " " + enum_name(m);
                    // --sort type and material build the same program (only the key table
                    // differs), and PoCL keeps programs it built in memory: one cold build.
                    clear_caches(pocl_cache, tide_cache);
                    double cold = render(scene, dev, o).build.seconds;
                    r.cold = m == SortMode::Material ? -1.0 : cold;
                    RenderResult c = render(scene, dev, o);
                    r.cached = c.build.seconds;
                    r.hit =
                        c.build.cache_hit || !c.build.cached;  // a driver's cache: not ours to miss
                    o.spp = spp;
                    rows.push_back(r);
                    opts.push_back(o);
                }
            for (int round = 0; round < rounds; ++round)
                for (size_t i = 0; i < rows.size(); ++i) {
                    RenderResult p = render(scene, dev, opts[i]);
                    rows[i].samples_per_s = std::max(rows[i].samples_per_s, p.samples / p.seconds);
                }
            for (size_t i = 0; i < rows.size(); ++i) {
                Row& r = rows[i];
                opts[i].profile = true;
                stage_ms(render(scene, dev, opts[i]).stats, r.ms);
                char cold_s[16] = "  as type";
                if (r.cold >= 0.0) std::snprintf(cold_s, sizeof cold_s, "%9.2f", r.cold);
                std::printf("%-22s %9s %8.3f%s %11.0f |           %7.2f %7.2f %7.2f %7.2f %7.2f\n",
                            r.config.c_str(), cold_s, r.cached, r.hit ? " " : "!", r.samples_per_s,
                            r.ms[0], r.ms[1], r.ms[2], r.ms[3], r.ms[4]);
                std::fflush(stdout);
            }
        }
        std::printf("\n(! after cached s: the second build missed the cache)\n");
    } catch (const Error& e) {
        std::fprintf(stderr, "tide_sort_bench: error: %s\n", e.what());
        fs::remove_all(tmp);
        return 1;
    }
    fs::remove_all(tmp);
    return 0;
}
