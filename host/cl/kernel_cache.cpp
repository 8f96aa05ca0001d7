#include "cl/kernel_cache.h"

#include "error.h"

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace tide {
namespace {
namespace fs = std::filesystem;

// Entry layout: magic, payload size, payload checksum (both little-endian 64-bit), payload.
constexpr char kMagic[8] = {'T', 'I', 'D', 'E', 'K', 'C', '1', '\n'};
constexpr size_t kHeader = 24;

// FNV-1a, 64 bits, from a given basis: two bases give the 128-bit entry name.
uint64_t fnv1a(const void* data, size_t n, uint64_t h = 0xcbf29ce484222325ull) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}

std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

void put64(unsigned char* p, uint64_t v) {
    for (int i = 0; i < 8; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}
uint64_t get64(const unsigned char* p) {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
    return v;
}
}  // namespace

std::string kernel_cache_dir() {
    if (std::string d = env("TIDE_CACHE_DIR"); !d.empty()) return d;
    if (std::string d = env("XDG_CACHE_HOME"); !d.empty()) return d + "/tide";
    if (std::string d = env("HOME"); !d.empty()) return d + "/.cache/tide";
    return "";
}

bool binary_cache_enabled(const cl::Device& device) {
    const std::string mode = env("TIDE_BINARY_CACHE");
    if (mode != "" && mode != "auto" && mode != "on" && mode != "off")
        throw Error("TIDE_BINARY_CACHE=" + mode + ": expected on, off or auto");
    if (mode == "off" || kernel_cache_dir().empty()) return false;
    if (mode == "on") return true;
    const std::string platform =
        cl::Platform(device.getInfo<CL_DEVICE_PLATFORM>()).getInfo<CL_PLATFORM_NAME>();
    const bool pocl_caches = platform.find("Portable Computing Language") != std::string::npos &&
                             env("POCL_KERNEL_CACHE") != "0";
    return !pocl_caches;
}

std::string kernel_cache_path(const cl::Device& device, const std::string& source,
                              const std::string& options) {
    // Fields separated by a NUL, which none of them contains, so no two keys run together.
    std::string key = device.getInfo<CL_DEVICE_NAME>() + '\0' +
                      device.getInfo<CL_DEVICE_VERSION>() + '\0' +
                      device.getInfo<CL_DRIVER_VERSION>() + '\0' + options + '\0' + source;
    char name[40];
    std::snprintf(
        name, sizeof name, "%016llx%016llx",
        static_cast<unsigned long long>(fnv1a(key.data(), key.size())),
        static_cast<unsigned long long>(fnv1a(key.data(), key.size(), 0x84222325cbf29ce4ull)));
    return kernel_cache_dir() + "/" + name + ".bin";
}

std::vector<unsigned char> read_cache_entry(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return {};
    std::vector<unsigned char> all((std::istreambuf_iterator<char>(f)),
                                   std::istreambuf_iterator<char>());
    if (all.size() <= kHeader || std::memcmp(all.data(), kMagic, 8) != 0) return {};
    uint64_t size = get64(&all[8]), sum = get64(&all[16]);
    if (size != all.size() - kHeader || fnv1a(&all[kHeader], size) != sum) return {};
    return std::vector<unsigned char>(all.begin() + kHeader, all.end());
}

bool write_cache_entry(const std::string& path, const std::vector<unsigned char>& binary) {
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    // A name no other writer uses: the process id, a per-process counter and a random number.
    static std::atomic<unsigned> counter{0};
    std::random_device rd;
    std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." +
                      std::to_string(counter++) + "." + std::to_string(rd());
    unsigned char header[kHeader];
    std::memcpy(header, kMagic, 8);
    put64(header + 8, binary.size());
    put64(header + 16, fnv1a(binary.data(), binary.size()));
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return false;
    bool ok = std::fwrite(header, 1, kHeader, f) == kHeader &&
              std::fwrite(binary.data(), 1, binary.size(), f) == binary.size() &&
              std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
    ok = std::fclose(f) == 0 && ok;
    if (ok) ok = std::rename(tmp.c_str(), path.c_str()) == 0;
    if (!ok) std::remove(tmp.c_str());
    return ok;
}
}  // namespace tide
