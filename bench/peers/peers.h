// `tide bench peers`: Tide against Mitsuba 3 (its llvm_ad_rgb and scalar_rgb variants, through
// the Python package) on the same scene files at the same resolution, samples per pixel and
// depth, on the same number of threads: seconds and samples/s of each, and each one's MSE
// against one common reference (a high-spp render by Mitsuba's llvm_ad_rgb, cached), with the
// ratios Tide / Mitsuba of samples/s and of efficiency 1 / (MSE x seconds). Also the bias
// between Tide's and Mitsuba's high-spp images: how differently they read the same file.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tide::bench {
struct PeersOptions {
    std::vector<std::string> scenes;  // scene files; empty: every scenes/*.xml
    std::string python;               // empty: $TIDE_PEERS_PYTHON, else python3
    std::vector<std::string> variants = {"llvm_ad_rgb", "scalar_rgb"};
    int width = 96;               // image width; the height keeps the scene's aspect ratio
    uint32_t spp = 16;            // timed renders
    uint32_t max_depth = 0;       // > 0: forced on every renderer; 0: each file's own
    bool box_filter = false;      // force a box pixel filter on every renderer
    int repeats = 3;              // timed renders per renderer (seeds 0, 1, ...)
    int threads = 2;              // Dr.Jit's pool; PoCL's compute units (POCL_CPU_MAX_CU_NUM)
    uint32_t ref_spp = 1024;      // the common reference (Mitsuba llvm_ad_rgb)
    uint32_t tide_ref_spp = 256;  // Tide's high-spp image, for the bias
    std::string device;           // --device SPEC
    std::string json;             // "" for none
    std::string keep;             // directory to keep the timed images in ("": a temporary one)
};

// Prints the table (and writes the JSON); returns the exit status: 0 also when Mitsuba is
// not importable (the bench is skipped with a message). Throws tide::Error on bad options (a
// variant, a scene file); the numbers' ranges are checked by the command line (cmd_bench.cpp).
int run_peers(const PeersOptions& options);
}  // namespace tide::bench
