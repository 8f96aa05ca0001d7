// sort_scan: exclusive prefix sums of the histogram rows of sort_count. Work-item k scans the
// row of key k in place (each block's first position among the paths of key k) and writes
// the row's total, the number of paths of key k, which the host reads (one read per bounce)
// to size the shade launches and to place each key's range.
// Inputs: sort_hist (keys x blocks). Outputs: sort_hist scanned, sort_totals[keys].
#include "shared/kernel_args.h"
#include "shared/path_state.h"

__kernel void sort_scan(TIDE_PS_PARAMS uint blocks TIDE_KA_PARAMS(TIDE_KA_SORT_SCAN)) {
    uint k = get_global_id(0);
    if (k >= key_count) return;
    __global uint* row = sort_hist + k * blocks;
    uint sum = 0u;
    for (uint b = 0; b < blocks; ++b) {
        uint c = row[b];
        row[b] = sum;
        sum += c;
    }
    sort_totals[k] = sum;
}
