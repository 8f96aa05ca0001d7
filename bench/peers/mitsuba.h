// `tide bench peers`: Mitsuba 3 run through its Python package, by the driver
// bench/peers/mitsuba_render.py (embedded in the binary at build time and written to the
// bench's work directory), one process per scene and variant.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tide::bench {
struct MitsubaProbe {
    bool ok = false;
    std::string reason;  // why not, when !ok
    std::string mitsuba, drjit, libllvm;
    std::vector<std::string> variants;
};

struct MitsubaSettings {
    std::string variant;
    int width = 0, height = 0;
    uint32_t spp = 0, max_depth = 0, seed = 0;  // max_depth 0: the file's own
    bool box_filter = false;                    // replace the file's rfilter by a box
    int threads = 2;
    int repeats = 1;  // timed renders, seeds seed, seed + 1, ...: OUT<r>.exr
    int passes = 0;   // > 0: a reference, the mean of `passes` renders written to OUT
};

// What the driver printed (its JSON line), or why it failed.
struct MitsubaRun {
    bool ok = false;
    std::string error;  // the failure's telling line (a Python exception, an LLVM error)
    nlohmann::json info;
};

class MitsubaDriver {
  public:
    // Writes the driver into work_dir. Throws tide::Error when it cannot.
    MitsubaDriver(std::string python, const std::string& work_dir);
    const std::string& python() const { return python_; }
    static const char* text();  // the driver's source (part of the reference cache key)

    MitsubaProbe probe() const;
    MitsubaRun render(const std::string& scene, const MitsubaSettings& s,
                      const std::string& out) const;

  private:
    friend class MitsubaSession;
    std::vector<std::string> argv(const std::string& scene, const MitsubaSettings& s) const;
    std::string python_, script_;
};

// The driver in --serve mode: the scene loaded and warmed up once, then one timed render per
// call, so that the bench can interleave renderers render by render. The caller ignores
// SIGPIPE while sessions live (a driver that died must read as an error, not end the bench).
class MitsubaSession {
  public:
    MitsubaSession(const MitsubaDriver& driver, const std::string& scene, const MitsubaSettings& s);
    ~MitsubaSession();
    MitsubaSession(const MitsubaSession&) = delete;
    MitsubaSession& operator=(const MitsubaSession&) = delete;

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    const nlohmann::json& info() const { return info_; }  // load and warm-up seconds
    // A timed render with this seed written to `out`: its seconds, or < 0 (error() says why).
    double render(uint32_t seed, const std::string& out);

  private:
    bool next_json(nlohmann::json& j);  // false with error_ set when the driver ended
    int pid_ = -1;
    FILE* to_ = nullptr;    // the driver's stdin
    FILE* from_ = nullptr;  // its stdout and stderr
    std::string output_;    // what it printed besides the answers
    std::string error_;
    nlohmann::json info_;
};
}  // namespace tide::bench
