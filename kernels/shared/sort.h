// The shading key of a queued path, which the counting sort after extend (sort_count,
// sort_scan, sort_scatter) groups by: the host's key of the material hit, or the miss key for
// an escaped ray. The host numbers keys by BRDF type, so every shade kernel gets one contiguous
// range of the sorted queue (host/render/sort_keys.h has the numbering).
#ifndef TIDE_SHARED_SORT_H
#define TIDE_SHARED_SORT_H
#include "bvh.h"  // TIDE_NO_HIT
#include "path_state.h"

// Queue entries one work-item of sort_count / sort_scatter handles, in order. Per block and
// key the histogram has one counter, so larger blocks mean a smaller histogram and scan.
#define TIDE_SORT_BLOCK 256u

TIDE_FN uint sort_key(TIDE_GLOBAL const uint* hit_prim, TIDE_GLOBAL const uint* hit_mat,
                      TIDE_GLOBAL const uint* mat_key, uint miss_key, uint slot) {
    return hit_prim[slot] == TIDE_NO_HIT ? miss_key : mat_key[hit_mat[slot]];
}
#endif
