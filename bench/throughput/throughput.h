// `tide bench throughput`: extend (closest hit) and connect (any hit) Mrays/s of the OpenCL
// kernels, of the same BVH and algorithm compiled natively, and of Embree 3, on the same ray
// batches in one run; their ratios; hits checked against Embree; node visits and triangle
// tests per ray; samples/s of the wavefront and of a megakernel of the same code. The JSON
// file holds every figure printed.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace tide::bench {
struct ThroughputOptions {
    std::vector<std::string> scenes;  // throughput_scene_names() when empty
    size_t rays = 1u << 20;           // per batch
    int threads = 2;                  // native and Embree threads
    int repeats = 5;
    double min_seconds = 0.1;   // per repeat
    size_t check_rays = 10000;  // sample checked against Embree, per batch
    int render_size = 256;      // the profiled render: size x size pixels
    uint32_t render_spp = 2;    // its samples per pixel; 0: no render
    // Wavefront against megakernel: renders of render_size^2 pixels at this spp; 0: none.
    uint32_t pipeline_spp = 4;
    std::string device;  // --device SPEC
    std::string json;    // "" for none
};

// Prints the tables (and writes the JSON); returns the exit status. Throws tide::Error on bad
// options (an unknown scene); the numbers' ranges are checked by the command line
// (host/app/cmd_bench.cpp).
int run_throughput(const ThroughputOptions& options);
}  // namespace tide::bench
