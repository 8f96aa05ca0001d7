// sort_scatter: the stable scatter of the counting sort. Work-item b walks block b in queue
// order, as sort_count did, and writes each slot to its key's first free position: the key's
// range start (sort_offsets, the host's exclusive scan of the totals) plus the block's scanned
// count, which it advances (column b of sort_hist belongs to work-item b alone).
// Inputs: queue[0, n), hit_prim, hit_mat, sort_hist scanned, sort_offsets[keys]. Outputs:
// sorted[0, n).
#include "shared/kernel_args.h"
#include "shared/sort.h"

__kernel void sort_scatter(TIDE_PS_PARAMS __global const uint* restrict queue, uint n,
                           uint blocks TIDE_KA_PARAMS(TIDE_KA_SORT_SCATTER)) {
    uint b = get_global_id(0);
    if (b >= blocks) return;
    uint end = min(n, (b + 1u) * TIDE_SORT_BLOCK);
    for (uint i = b * TIDE_SORT_BLOCK; i < end; ++i) {
        uint slot = queue[i];
        uint k = sort_key(ps_hit_prim, ps_hit_mat, mat_key, miss_key, slot);
        __global uint* next = sort_hist + k * blocks + b;
        sorted[sort_offsets[k] + *next] = slot;
        *next += 1u;
    }
}
