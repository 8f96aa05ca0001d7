// Timing protocol of the throughput bench: each tracer's first pass is timed apart (PoCL
// compiles a kernel on its first launch); then each repeat runs enough passes to last at least
// the minimum time, and the tracers take turns repeat by repeat, so a burst of load on the
// shared machine hits them all alike.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace tide::bench {
struct Timing {
    double first_ms = 0.0;   // the first pass
    int passes = 0;          // passes per repeat
    std::vector<double> ms;  // per pass, one entry per repeat
    double min_ms = 0.0, median_ms = 0.0;
    double best_mrays = 0.0, median_mrays = 0.0;  // from min_ms and median_ms
};

struct Timed {
    std::string name;
    std::function<void()> pass;  // traces the whole batch once
    Timing timing;
};

// Times every entry of `tracers` over a batch of `rays` rays.
void time_in_turns(std::vector<Timed>& tracers, size_t rays, int repeats, double min_seconds);
}  // namespace tide::bench
