// `tide bench convergence`: error against time. For each scene of a suite and each
// configuration (configs.h), renders samples [0, spp) at doubling spp in process (the samples
// of each step added to the last step's, so a point's time is that of all its samples), and
// measures MSE, relMSE and efficiency against a cached high-spp reference (reference.h). With
// --rounds R, every configuration runs R times, interleaved, and each step keeps its shortest
// time (the images are the same bits each time).
// Writes convergence.csv, convergence.json, summary.md and, through bench/convergence/plot.py
// (python3 with matplotlib), one PNG per scene.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tide::convergence {
struct ConvergenceOptions {
    std::vector<std::string> scenes;   // built-in names, names of scenes/*.xml, or files
    std::vector<std::string> configs;  // empty: all
    uint32_t min_spp = 1, max_spp = 64;
    uint32_t reference_factor = 16;  // the reference has this many times max_spp (>= 16)
    int width = 64, height = 0;      // height 0: from the scene's aspect ratio
    uint32_t seed = 1;               // the references use seed + 1000
    uint32_t rounds = 1;             // interleaved rounds; each step's shortest time counts
    std::string out = "convergence";
    std::string cache;  // "" : <kernel cache dir>/convergence
    std::string device;
    bool plots = true;
};

int run_convergence(const ConvergenceOptions& options);
}  // namespace tide::convergence
