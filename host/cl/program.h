// Building the OpenCL program: source assembly from kernels/ (embedded, or from disk when the
// environment variable TIDE_KERNEL_DIR names a kernels/ directory), #include expansion with
// #line directives so compiler messages name the right file, and builds that fail with the log.
#pragma once
#include <CL/opencl.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace tide {
// Text of a file under kernels/ (e.g. "shared/bvh.h"), or of a generated shade kernel
// "shade_<name>.cl" (shade_kernel_source). Throws tide::Error if missing.
std::string kernel_file(const std::string& path);

// The source of the shade kernel of BRDF type t, shade_<name>: kernels/shade_surface.inc
// instantiated for that type of the registry (kernels/shared/brdf_list.h).
std::string shade_kernel_source(uint32_t brdf_type);

// The given stage files, each with its #include "..." lines replaced by the included text
// (each header once), and #line directives naming the original file and line. The expansion
// does not evaluate #if: keep #include lines out of conditionals, or a header first included
// inside a false branch vanishes for every later file.
std::string assemble_source(const std::vector<std::string>& files);

// Like assemble_source, for a file outside kernels/ given by its name and text (test kernels);
// its #include "..." lines resolve against kernels/.
std::string assemble_source_text(const std::string& name, const std::string& text);

// How a build went: wall time of building (or loading) the program, whether Tide's kernel
// binary cache (cl/kernel_cache.h) was used for this device and whether it had the program.
struct BuildReport {
    double seconds = 0.0;
    bool cached = true;  // false: the cache is off for this device (binary_cache_enabled)
    bool cache_hit = false;
};

// "kernel cache hit", "kernel cache miss", or "the driver's kernel cache" when Tide's is off.
const char* cache_state(const BuildReport& report);

// Builds with "-cl-std=CL1.2" plus `options` (all -D options come through here), from the
// kernel binary cache when it has this build, else from source (and stores it there). On
// failure throws tide::Error whose message holds the build log.
cl::Program build_program(const cl::Context& context, const cl::Device& device,
                          const std::vector<std::string>& files, const std::string& options,
                          BuildReport* report = nullptr);
cl::Program build_program_source(const cl::Context& context, const cl::Device& device,
                                 const std::string& source, const std::string& options,
                                 BuildReport* report = nullptr);
}  // namespace tide
