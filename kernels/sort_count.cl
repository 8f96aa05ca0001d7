// sort_count: the histogram of the counting sort of the extension queue by shading key
// (shared/sort.h). Work-item b counts block b (TIDE_SORT_BLOCK consecutive queue entries)
// serially into column b of the key-major histogram hist[key * blocks + b]: no atomics, and
// sort_scatter replays the same order, so the sort is stable and its result deterministic.
// Inputs: queue[0, n) of slots, their hit_prim and hit_mat. Outputs: hist (keys x blocks).
#include "shared/sort.h"

__kernel void sort_count(TIDE_PS_PARAMS __global const uint* restrict queue, uint n,
                         __global const uint* restrict mat_key, uint miss_key, uint keys,
                         uint blocks, __global uint* restrict hist) {
    uint b = get_global_id(0);
    if (b >= blocks) return;
    for (uint k = 0; k < keys; ++k) hist[k * blocks + b] = 0u;
    uint end = min(n, (b + 1u) * TIDE_SORT_BLOCK);
    for (uint i = b * TIDE_SORT_BLOCK; i < end; ++i)
        hist[sort_key(ps_hit_prim, ps_hit_mat, mat_key, miss_key, queue[i]) * blocks + b] += 1u;
}
