// One render from RenderArgs to its output files, as `tide render` and each job of `tide
// batch` run it: the scene loaded, --resume read, checkpoints written, the outputs written
// (marked partial when the range is not done), the summary printed unless quiet.
#pragma once
#include <atomic>
#include <string>
#include <vector>

#include "app/render_args.h"
#include "cl/device.h"

namespace tide::app {
struct JobResult {
    bool complete = false;       // every requested sample rendered (no time limit or stop hit)
    double spp = 0.0;            // samples per pixel in the outputs (a resumed part included)
    double seconds = 0.0;        // waves only
    double setup_seconds = 0.0;  // BVH build, program build, upload
    double samples_per_second = 0.0;
    Film::Summary error;  // mean radiance, its standard error, rms per-pixel error
    size_t paths = 0, bytes_per_path = 0;
    std::vector<std::string> outputs;
};

// While it lives, SIGINT and SIGTERM set flag() (renders stop after the wave in flight)
// instead of killing the process. One at a time.
class StopOnSignals {
  public:
    StopOnSignals();
    ~StopOnSignals();
    const std::atomic<bool>* flag() const;
    bool stopped() const { return flag()->load(); }
    int signal() const;  // the signal that stopped it, 0: none
};

// Throws tide::Error on bad input. `stop`: as RenderOptions::stop.
JobResult render_to_files(const RenderArgs& a, const DeviceInfo& device,
                          const std::atomic<bool>* stop);
}  // namespace tide::app
