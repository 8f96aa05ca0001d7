// compact: turns the flags shade wrote into the next extension queue and the shadow queue.
// Pushes are aggregated per work-group: a serial scan in local memory, then one global atomic
// per queue and group (one atomic per work-item is serialized on CPUs: docs/pocl.md, Atomics).
// Inputs: queue[0, n) of slots, their flags. Outputs: next_queue, shadow_queue, counters.
#include "shared/path_state.h"
#include "shared/scene_types.h"

#define TIDE_COMPACT_GROUP 64

__kernel __attribute__((reqd_work_group_size(TIDE_COMPACT_GROUP, 1, 1))) void compact(
    TIDE_PS_PARAMS __global const uint* restrict queue, uint n, __global uint* restrict next_queue,
    __global uint* restrict shadow_queue, __global Counters* restrict counters) {
    __local uint flags_l[TIDE_COMPACT_GROUP];
    __local uint off_next[TIDE_COMPACT_GROUP], off_shadow[TIDE_COMPACT_GROUP];
    __local uint base_next, base_shadow;
    uint i = get_global_id(0), lid = get_local_id(0);
    uint slot = i < n ? queue[i] : 0u;
    uint f = i < n ? ps_flags[slot] : 0u;
    flags_l[lid] = f;
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lid == 0) {
        uint a = 0, s = 0;
        for (uint k = 0; k < TIDE_COMPACT_GROUP; ++k) {
            off_next[k] = a;
            off_shadow[k] = s;
            a += (flags_l[k] & TIDE_PATH_ALIVE) != 0u;
            s += (flags_l[k] & TIDE_PATH_SHADOW) != 0u;
        }
        base_next = a ? atomic_add(&counters->next_count, a) : 0u;
        base_shadow = s ? atomic_add(&counters->shadow_count, s) : 0u;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    if (f & TIDE_PATH_ALIVE) next_queue[base_next + off_next[lid]] = slot;
    if (f & TIDE_PATH_SHADOW) shadow_queue[base_shadow + off_shadow[lid]] = slot;
}
