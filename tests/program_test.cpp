// Program assembly and build errors: #line directives make compiler messages name the right
// kernel file and line, also for code that comes from an included header.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cl/embedded.h"
#include "cl/program.h"
#include "error.h"
#include "test_util.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

TEST(Program, AssembledSourceKeepsFileAndLine) {
    std::string src = assemble_source({"extend.cl"});
    EXPECT_NE(src.find("#line 1 \"kernels/extend.cl\""), std::string::npos);
    EXPECT_NE(src.find("#line 1 \"kernels/shared/bvh.h\""), std::string::npos);
    // Each header once, although several files include it.
    size_t first = src.find("#line 1 \"kernels/shared/compat.h\"");
    ASSERT_NE(first, std::string::npos);
    EXPECT_EQ(src.find("#line 1 \"kernels/shared/compat.h\"", first + 1), std::string::npos);
}

TEST(Program, BuildErrorNamesFileAndLine) {
    // A copy of kernels/ with an error on line 3 of shared/sampling.h.
    fs::path dir = fs::temp_directory_path() / ("tide_kernels_" + std::to_string(::getpid()));
    for (int i = 0; i < kEmbeddedKernelCount; ++i) {
        fs::path p = dir / kEmbeddedKernels[i].path;
        fs::create_directories(p.parent_path());
        std::string text = kEmbeddedKernels[i].text;
        if (std::string(kEmbeddedKernels[i].path) == "shared/sampling.h") {
            size_t line3 = text.find('\n', text.find('\n') + 1) + 1;
            text.insert(line3, "this_is_not_opencl;\n");
        }
        std::ofstream(p) << text;
    }
    ::setenv("TIDE_KERNEL_DIR", dir.c_str(), 1);
    DeviceInfo dev = test::device();
    cl::Context ctx(dev.device);
    try {
        build_program(ctx, dev.device, {"shade_lambert.cl"},
                      "-DTIDE_LIGHT_POW2=1u -DTIDE_MISS_TYPE=0u");
        ADD_FAILURE() << "the broken program built";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("kernels/shared/sampling.h:3:"), std::string::npos)
            << e.what();
    }
    ::unsetenv("TIDE_KERNEL_DIR");
    fs::remove_all(dir);
}
}  // namespace
}  // namespace tide
