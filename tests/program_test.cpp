// Program assembly and build errors: #line directives make compiler messages name the right
// kernel file and line, also for code that comes from an included header.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cl/embedded.h"
#include "cl/kernel_cache.h"
#include "cl/program.h"
#include "error.h"
#include "render/kernel_args.h"
#include "render/path_state.h"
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
// The kernel binary cache in a fresh directory under TIDE_CACHE_DIR (set inside the build tree
// by CTest), restored afterwards.
class KernelCache : public ::testing::Test {
  protected:
    void SetUp() override {
        const char* base = std::getenv("TIDE_CACHE_DIR");
        saved_ = base ? base : "";
        dir_ = (base ? fs::path(base) : fs::temp_directory_path()) /
               ("cache_test_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        ::setenv("TIDE_CACHE_DIR", dir_.c_str(), 1);
        ::setenv("TIDE_BINARY_CACHE", "on", 1);  // off by default on PoCL
    }
    void TearDown() override {
        ::unsetenv("TIDE_BINARY_CACHE");
        fs::remove_all(dir_);
        if (saved_.empty())
            ::unsetenv("TIDE_CACHE_DIR");
        else
            ::setenv("TIDE_CACHE_DIR", saved_.c_str(), 1);
    }
    // Builds shade_lambert and checks the program has its kernel.
    BuildReport build() {
        BuildReport r;
        cl::Program p = build_program(ctx_, dev_.device, {"shade_lambert.cl"}, kOptions, &r);
        EXPECT_NO_THROW(cl::Kernel(p, "shade_lambert"));
        return r;
    }
    std::string entry() const {
        return kernel_cache_path(dev_.device, assemble_source({"shade_lambert.cl"}),
                                 std::string("-cl-std=CL1.2 ") + kOptions);
    }
    static constexpr const char* kOptions = "-DTIDE_LIGHT_POW2=1u -DTIDE_MISS_TYPE=0u";
    DeviceInfo dev_ = test::device();
    cl::Context ctx_{dev_.device};
    fs::path dir_;
    std::string saved_;
};

TEST_F(KernelCache, SecondBuildHits) {
    EXPECT_FALSE(build().cache_hit);
    ASSERT_TRUE(fs::exists(entry()));
    EXPECT_TRUE(build().cache_hit);
    // Other options are another entry.
    BuildReport r;
    build_program(ctx_, dev_.device, {"shade_lambert.cl"}, std::string(kOptions) + " -DX", &r);
    EXPECT_FALSE(r.cache_hit);
}

TEST_F(KernelCache, CorruptEntriesAreRebuilt) {
    build();
    const std::string path = entry();
    const auto size = fs::file_size(path);
    std::string full;
    {
        std::ifstream in(path, std::ios::binary);
        full.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    // A flipped byte (checksum), a truncated file (size), garbage with a valid header and
    // checksum (a binary the driver rejects): each is rebuilt and replaced by a good entry.
    std::string flipped = full, truncated = full.substr(0, full.size() / 2);
    flipped[flipped.size() / 2] ^= 0x55;
    for (const std::string& bad : {flipped, truncated}) {
        std::ofstream(path, std::ios::binary | std::ios::trunc) << bad;
        EXPECT_FALSE(build().cache_hit);
        EXPECT_EQ(fs::file_size(path), size);
        EXPECT_TRUE(build().cache_hit);
    }
    std::vector<unsigned char> garbage(4096, 0xab);
    ASSERT_TRUE(write_cache_entry(path, garbage));
    EXPECT_FALSE(build().cache_hit);
    EXPECT_TRUE(build().cache_hit);
    // No temporary files are left behind.
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
    EXPECT_EQ(files, 1);
}
// By default Tide leaves PoCL's programs to PoCL's own cache: nothing is stored, every build
// reports it; `off` stores nothing anywhere, and another value is an error naming it.
TEST_F(KernelCache, AutoLeavesPoclToItsOwnCache) {
    const std::string platform =
        cl::Platform(dev_.device.getInfo<CL_DEVICE_PLATFORM>()).getInfo<CL_PLATFORM_NAME>();
    ASSERT_NE(platform.find("Portable Computing Language"), std::string::npos) << platform;
    for (const char* mode : {"auto", "off"}) {
        ::setenv("TIDE_BINARY_CACHE", mode, 1);
        BuildReport r = build();
        EXPECT_FALSE(r.cached) << mode;
        EXPECT_STREQ(cache_state(r), "the driver's kernel cache");
        EXPECT_FALSE(fs::exists(entry())) << mode;
    }
    ::setenv("TIDE_BINARY_CACHE", "yes", 1);
    try {
        build_program(ctx_, dev_.device, {"shade_lambert.cl"}, kOptions);
        FAIL() << "no error for TIDE_BINARY_CACHE=yes";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("TIDE_BINARY_CACHE=yes"), std::string::npos)
            << e.what();
    }
}

// The stage kernels' shared arguments (kernels/shared/kernel_args.h) as the host binds them
// (host/render/kernel_args.h): every argument fits its parameter (setArg throws otherwise)
// and they end at the kernel's last parameter, with and without the conditional parts.
TEST(KernelArgs, BindersFillEveryParameter) {
    DeviceInfo dev = test::device();
    cl::Context ctx(dev.device);
    struct Case {
        const char* options;
        uint32_t groups;
        bool blend, aov, instanced;
    };
    const uint32_t base = TIDE_PSG_MIS | TIDE_PSG_NEE;
    for (const Case& c : {Case{"", base, false, false, false},
                          Case{" -DTIDE_BLEND=1 -DTIDE_TEXTURES -DTIDE_AOV -DTIDE_INSTANCES",
                               base | TIDE_PSG_UV | TIDE_PSG_AOV, true, true, true}}) {
        const std::string opts = std::string("-DTIDE_LIGHT_POW2=1u -DTIDE_MISS_TYPE=0u ") +
                                 "-DTIDE_ESTIMATOR=0 -DTIDE_PS_GROUPS=" + std::to_string(c.groups) +
                                 "u" + c.options;
        cl::Program p =
            build_program(ctx, dev.device,
                          {"generate.cl", "extend.cl", "shade_lambert.cl", "connect.cl",
                           "accumulate.cl", "regenerate.cl", "megakernel.cl", "sort_count.cl",
                           "sort_scan.cl", "sort_scatter.cl", "miss.cl"},
                          opts);
        KernelArgs args;
        args.blend = c.blend;
        args.aov = c.aov;
        args.instanced = c.instanced;
        // The path state, then the per-launch arguments the pipelines set themselves.
        const cl_uint ps = static_cast<cl_uint>(PathStateBuffers::field_count(c.groups));
        using Binder = cl_uint (KernelArgs::*)(cl::Kernel&, cl_uint) const;
        auto expect_all = [&](const char* name, cl_uint per_launch, Binder set) {
            cl::Kernel k(p, name);
            EXPECT_EQ((args.*set)(k, ps + per_launch), k.getInfo<CL_KERNEL_NUM_ARGS>())
                << name << ", " << opts;
        };
        expect_all("generate", 3, &KernelArgs::set_generate);
        expect_all("extend", 2, &KernelArgs::set_extend);
        expect_all("shade_lambert", 2, &KernelArgs::set_shade);
        expect_all("miss", 2, &KernelArgs::set_shade);
        expect_all("connect", 2, &KernelArgs::set_connect);
        expect_all("accumulate", 3, &KernelArgs::set_accumulate);
        expect_all("regenerate", 3, &KernelArgs::set_regenerate);
        expect_all("megakernel", 2, &KernelArgs::set_megakernel);
        expect_all("sort_count", 3, &KernelArgs::set_sort_count);  // queue, n, blocks
        expect_all("sort_scan", 1, &KernelArgs::set_sort_scan);    // blocks
        expect_all("sort_scatter", 3, &KernelArgs::set_sort_scatter);
    }
}
}  // namespace
}  // namespace tide
