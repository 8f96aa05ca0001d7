// generate: the first camera rays of a chunk of the render (shared/pool.h): each slot of the
// pool starts its first sample of the chunk, and the slots that have one form the extension
// queue; those that have none go idle until the next chunk.
// Inputs: the chunk and the pool's shape. Outputs: the path state of the pool's slots, queue
// and counters->next_count (its length).
#include "shared/generate_path.h"
#include "shared/kernel_args.h"
#include "shared/pool.h"
#include "shared/queue.h"

__kernel __attribute__((reqd_work_group_size(TIDE_QUEUE_GROUP, 1, 1))) void generate(
    TIDE_PS_PARAMS __global uint* restrict queue, uint n,
    PoolChunk chunk TIDE_KA_PARAMS(TIDE_KA_GENERATE)) {
    __local uint want_l[TIDE_QUEUE_GROUP], off_l[TIDE_QUEUE_GROUP], base_l;
    uint slot = get_global_id(0);
    ulong j = slot < n ? pool_first(chunk, slot) : TIDE_POOL_DONE;
    if (j != TIDE_POOL_DONE)
        generate_path(TIDE_PS_ARGS slot, j, cam, seed);
    else if (slot < n)
        ps_flags[slot] = TIDE_PATH_IDLE;
    queue_push(j != TIDE_POOL_DONE, slot, want_l, off_l, &base_l, queue, &counters->next_count);
}
