// sort_count: the histogram of the counting sort of the extension queue by shading key
// (shared/sort.h). Work-item b counts block b (TIDE_SORT_BLOCK consecutive queue entries)
// serially into column b of the key-major histogram hist[key * blocks + b]: no atomics, and
// sort_scatter replays the same order, so the sort is stable and its result deterministic.
// Inputs: queue[0, n) of slots, their hit_prim and hit_mat. Outputs: sort_hist (keys x blocks).
#include "shared/kernel_args.h"
#include "shared/sort.h"

__kernel void sort_count(TIDE_PS_PARAMS __global const uint* restrict queue, uint n,
                         uint blocks TIDE_KA_PARAMS(TIDE_KA_SORT_COUNT)) {
    uint b = get_global_id(0);
    if (b >= blocks) return;
    for (uint k = 0; k < key_count; ++k) sort_hist[k * blocks + b] = 0u;
    uint end = min(n, (b + 1u) * TIDE_SORT_BLOCK);
    for (uint i = b * TIDE_SORT_BLOCK; i < end; ++i)
        sort_hist[sort_key(ps_hit_prim, ps_hit_mat, mat_key, miss_key, queue[i]) * blocks + b] +=
            1u;
}
