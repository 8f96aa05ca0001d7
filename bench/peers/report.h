// `tide bench peers`: what one run measured, as printed and as JSON.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tide::bench {
// One renderer on one scene: its timed renders (seeds 0 .. repeats - 1) against the reference.
struct PeerRow {
    std::string renderer;  // "tide" or a Mitsuba variant
    bool ok = false;
    std::string error;            // why not, when !ok
    double load_seconds = 0.0;    // scene file to a renderable scene
    double first_seconds = 0.0;   // the untimed warm-up render: JIT or program build included
    double setup_seconds = 0.0;   // Tide: BVH, program (from the cache), upload per render
    std::vector<double> seconds;  // each timed render (the render alone)
    std::vector<double> mse;      // each timed render's MSE against the reference
    double median_seconds = 0.0, samples_per_s = 0.0;
    double mean_mse = 0.0, mean_rel_mse = 0.0;
    double efficiency = 0.0;  // 1 / (mean MSE x median seconds)
    double mse_own = -1.0;    // Tide: against its own high-spp image (its variance alone)
    double image_mean = 0.0;  // mean of the first timed image
};

// A high-spp image: how it was made, the variance of its mean (averaged over pixels and
// channels) and whether it came from the cache.
struct HighSpp {
    std::string renderer;
    uint32_t spp = 0;
    double seconds = 0.0, var_of_mean = 0.0, mean = 0.0;
    bool cached = false;
    std::string key;
};

// Tide's high-spp image against the reference: MSE = var(Tide) + var(reference) + bias^2.
struct Bias {
    double mse = 0.0, rel_mse = 0.0;
    double bias2 = 0.0;          // mse - both variances: the squared bias, averaged
    double rel_mean_diff = 0.0;  // (mean Tide - mean reference) / mean reference
};

struct SceneRun {
    std::string name, path;
    std::string skipped;  // why the scene was not compared ("" when it was)
    int width = 0, height = 0;
    HighSpp reference, tide_high;
    Bias bias;
    std::vector<PeerRow> rows;  // tide first
};

struct PeersRun {
    nlohmann::ordered_json settings;  // options, versions, device, load
    std::vector<SceneRun> scenes;
};

// The scene's table rows, its ratio lines, its reference and bias line.
void print_scene(const SceneRun& s);
// Samples/s and efficiency of Tide over each other renderer of the scene.
nlohmann::ordered_json ratios(const SceneRun& s);
nlohmann::ordered_json to_json(const PeersRun& run);
}  // namespace tide::bench
