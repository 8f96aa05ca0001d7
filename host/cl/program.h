// Building the OpenCL program: source assembly from kernels/ (embedded, or from disk when the
// environment variable TIDE_KERNEL_DIR names a kernels/ directory), #include expansion with
// #line directives so compiler messages name the right file, and builds that fail with the log.
#pragma once
#include <CL/opencl.hpp>
#include <string>
#include <vector>

namespace tide {
// Text of a file under kernels/ (e.g. "shared/bvh.h"). Throws tide::Error if missing.
std::string kernel_file(const std::string& path);

// The given stage files, each with its #include "..." lines replaced by the included text
// (each header once), and #line directives naming the original file and line.
std::string assemble_source(const std::vector<std::string>& files);

// Builds with "-cl-std=CL1.2" plus `options` (all -D options come through here). On failure
// throws tide::Error whose message holds the build log.
cl::Program build_program(const cl::Context& context, const cl::Device& device,
                          const std::vector<std::string>& files, const std::string& options);
}  // namespace tide
