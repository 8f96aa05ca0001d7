// Work split over a fixed number of std::threads: chunks of consecutive items handed out by an
// atomic counter, so uneven chunks (rays that hit many nodes) balance between threads.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace tide::bench {
// A chunk size that gives every thread many chunks, in [64, 4096].
inline size_t chunk_for(size_t n, int threads) {
    return std::clamp<size_t>(n / (16 * static_cast<size_t>(threads)), 64, 4096);
}

// Calls f(begin, end) over [0, n) in chunks of `chunk`, on `threads` threads (the caller's
// thread is one of them).
template <class F>
void parallel_chunks(size_t n, int threads, size_t chunk, const F& f) {
    std::atomic<size_t> next{0};
    auto worker = [&] {
        for (;;) {
            size_t begin = next.fetch_add(chunk);
            if (begin >= n) return;
            f(begin, std::min(n, begin + chunk));
        }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
}
}  // namespace tide::bench
