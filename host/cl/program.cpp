#include "cl/program.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "cl/embedded.h"
#include "cl/kernel_cache.h"
#include "error.h"

namespace tide {
namespace {
std::string dirname_of(const std::string& path) {
    size_t slash = path.rfind('/');
    return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// Collapses "a/../b" left by includes such as "../shared/x.h".
std::string normalize(const std::string& path) {
    std::vector<std::string> parts;
    std::stringstream ss(path);
    for (std::string part; std::getline(ss, part, '/');) {
        if (part == "..") {
            if (!parts.empty()) parts.pop_back();
        } else if (!part.empty() && part != ".") {
            parts.push_back(part);
        }
    }
    std::string out;
    for (const std::string& p : parts) out += (out.empty() ? "" : "/") + p;
    return out;
}

// Headers are expanded once (a later #include of one is dropped); ".inc" files are templates,
// expanded at every #include.
void expand_text(const std::string& path, const std::string& text, const std::string& shown,
                 std::set<std::string>& seen, std::string& out);

void expand(const std::string& path, std::set<std::string>& seen, std::string& out) {
    bool is_template = path.size() > 4 && path.compare(path.size() - 4, 4, ".inc") == 0;
    if (!seen.insert(path).second && !is_template) return;
    expand_text(path, kernel_file(path), "kernels/" + path, seen, out);
}

// `path`: where includes resolve from (relative to kernels/); `shown`: the name in #line.
void expand_text(const std::string& path, const std::string& text, const std::string& shown,
                 std::set<std::string>& seen, std::string& out) {
    std::stringstream in(text);
    out += "#line 1 \"" + shown + "\"\n";
    int line_no = 0;
    for (std::string line; std::getline(in, line);) {
        ++line_no;
        size_t p = line.find_first_not_of(" \t");
        if (p != std::string::npos && line.compare(p, 8, "#include") == 0) {
            size_t q0 = line.find('"', p), q1 = line.find('"', q0 + 1);
            if (q0 != std::string::npos && q1 != std::string::npos) {
                expand(normalize(dirname_of(path) + line.substr(q0 + 1, q1 - q0 - 1)), seen, out);
                out += "#line " + std::to_string(line_no + 1) + " \"" + shown + "\"\n";
                continue;
            }
        }
        out += line;
        out += '\n';
    }
}
}  // namespace

std::string kernel_file(const std::string& path) {
    if (const char* dir = std::getenv("TIDE_KERNEL_DIR"); dir && *dir) {
        std::ifstream f(std::string(dir) + "/" + path);
        if (!f) throw Error(std::string("TIDE_KERNEL_DIR=") + dir + ": cannot read " + path);
        std::stringstream ss;
        ss << f.rdbuf();
        return ss.str();
    }
    for (int i = 0; i < kEmbeddedKernelCount; ++i)
        if (path == kEmbeddedKernels[i].path) return kEmbeddedKernels[i].text;
    throw Error("kernel file not embedded: " + path);
}

std::string assemble_source(const std::vector<std::string>& files) {
    std::set<std::string> seen;
    std::string out;
    for (const std::string& f : files) expand(f, seen, out);
    return out;
}

std::string assemble_source_text(const std::string& name, const std::string& text) {
    std::set<std::string> seen;
    std::string out;
    expand_text("", text, name, seen, out);
    return out;
}

cl::Program build_program(const cl::Context& context, const cl::Device& device,
                          const std::vector<std::string>& files, const std::string& options,
                          BuildReport* report) {
    return build_program_source(context, device, assemble_source(files), options, report);
}

namespace {
// The cached binary of this build, or a null program when there is none that loads.
cl::Program load_cached(const cl::Context& context, const cl::Device& device,
                        const std::string& path, const std::string& opts) {
    std::vector<unsigned char> binary = read_cache_entry(path);
    if (binary.empty()) return cl::Program();
    try {
        std::vector<cl_int> status;
        cl::Program program(context, {device}, cl::Program::Binaries{binary}, &status);
        program.build(std::vector<cl::Device>{device}, opts.c_str());
        return program;
    } catch (const cl::Error&) {
        return cl::Program();  // unloadable (a driver update the key missed): rebuilt
    }
}
}  // namespace

cl::Program build_program_source(const cl::Context& context, const cl::Device& device,
                                 const std::string& source, const std::string& options,
                                 BuildReport* report) {
    auto t0 = std::chrono::steady_clock::now();
    std::string opts = "-cl-std=CL1.2 " + options;
    // Oclgrind (the memory-safety check) cannot run what inlining leaves behind
    // (kernels/shared/compat.h); its kernels are the same code without inlining.
    const std::string platform =
        cl::Platform(device.getInfo<CL_DEVICE_PLATFORM>()).getInfo<CL_PLATFORM_NAME>();
    if (platform.find("Oclgrind") != std::string::npos) opts += " -DTIDE_NO_INLINE";
    const bool cached = !kernel_cache_dir().empty();
    const std::string path = cached ? kernel_cache_path(device, source, opts) : "";
    cl::Program program = cached ? load_cached(context, device, path, opts) : cl::Program();
    const bool hit = program() != nullptr;
    if (!hit) {
        program = cl::Program(context, source);
        try {
            program.build(std::vector<cl::Device>{device}, opts.c_str());
        } catch (const cl::Error& e) {
            std::string log = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device);
            throw Error("OpenCL program build failed (" + std::to_string(e.err()) + ", options \"" +
                        opts + "\"):\n" + log);
        }
        if (cached) {
            try {  // best effort: a device without binaries, a full disk only cost the next build
                std::vector<std::vector<unsigned char>> bins =
                    program.getInfo<CL_PROGRAM_BINARIES>();
                if (bins.size() == 1 && !bins[0].empty()) write_cache_entry(path, bins[0]);
            } catch (const cl::Error&) {
            }
        }
    }
    if (report) {
        report->cache_hit = hit;
        report->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return program;
}
}  // namespace tide
