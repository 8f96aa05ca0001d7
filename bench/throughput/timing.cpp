#include "throughput/timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tide::bench {
namespace {
double seconds_of(const std::function<void()>& f, int times) {
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < times; ++i) f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

void time_in_turns(std::vector<Timed>& tracers, size_t rays, int repeats, double min_seconds) {
    for (Timed& t : tracers) {
        t.timing = Timing{};
        t.timing.first_ms = 1e3 * seconds_of(t.pass, 1);
        double warm = seconds_of(t.pass, 1);  // sizes the repeats
        t.timing.passes = std::max(1, static_cast<int>(std::ceil(min_seconds / warm)));
    }
    for (int r = 0; r < repeats; ++r)
        for (Timed& t : tracers)
            t.timing.ms.push_back(1e3 * seconds_of(t.pass, t.timing.passes) / t.timing.passes);
    for (Timed& t : tracers) {
        std::vector<double> s = t.timing.ms;
        std::sort(s.begin(), s.end());
        t.timing.min_ms = s.front();
        size_t m = s.size() / 2;
        t.timing.median_ms = s.size() % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
        t.timing.best_mrays = rays / (1e3 * t.timing.min_ms);
        t.timing.median_mrays = rays / (1e3 * t.timing.median_ms);
    }
}
}  // namespace tide::bench
