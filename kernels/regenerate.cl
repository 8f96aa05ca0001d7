// regenerate: the pool's refill (docs/architecture.md, "Path pool"), run over every slot of the
// pool when half of it has ended since the last refill, and when the queue is empty.
// Each slot whose path ended since the last refill adds its sample into its film layer
// (shared/pool.h: no other slot writes it, so no atomics) and starts its next sample of the
// chunk, or goes idle when it has none; the slots whose paths are alive, going on or restarted,
// then form the extension queue in slot order, so the next stages read the path state in one
// ascending pass.
// Inputs: the path state of the pool's n slots, the chunk. Outputs: film (the slots' layers),
// aov_film, the path state of the slots restarted, queue and counters->next_count (its length).
#include "shared/aov.h"
#include "shared/film_add.h"
#include "shared/generate_path.h"
#include "shared/kernel_args.h"
#include "shared/pool.h"
#include "shared/queue.h"

__kernel __attribute__((reqd_work_group_size(TIDE_QUEUE_GROUP, 1, 1))) void regenerate(
    TIDE_PS_PARAMS __global uint* restrict queue, uint n,
    PoolChunk chunk TIDE_KA_PARAMS(TIDE_KA_REGENERATE)) {
    __local uint want_l[TIDE_QUEUE_GROUP], off_l[TIDE_QUEUE_GROUP], base_l;
    uint slot = get_global_id(0);
    uint f = slot < n ? ps_flags[slot] : TIDE_PATH_IDLE;
    if ((f & (TIDE_PATH_ALIVE | TIDE_PATH_IDLE)) == 0u) {  // ended: into the film, restart
        uint row = ps_sample[slot], pixel = traced_pixel(TIDE_PS_ARGS slot, cam);
        uint at = pool_layer(chunk, slot) * chunk.npix + pixel;
        FilmPixel fp = film[at];
        FilmDrops drops = {0u, 0u, 0u};
        film_add(TIDE_PS_ARGS slot, &fp, &drops);
        film[at] = fp;
#ifdef TIDE_AOV
        long aov[TIDE_AOV_CHANNELS];
        for (uint c = 0u; c < TIDE_AOV_CHANNELS; ++c) aov[c] = aov_film[at * TIDE_AOV_CHANNELS + c];
        aov_add(TIDE_PS_ARGS slot, aov_ids, aov);
        for (uint c = 0u; c < TIDE_AOV_CHANNELS; ++c) aov_film[at * TIDE_AOV_CHANNELS + c] = aov[c];
#endif
        film_drops(drops, counters);
        ulong next = pool_after(chunk, slot, row, pixel);
        if (next != TIDE_POOL_DONE)
            generate_path(TIDE_PS_ARGS slot, next, cam, seed);
        else
            ps_flags[slot] = TIDE_PATH_IDLE;
        f = next != TIDE_POOL_DONE ? TIDE_PATH_ALIVE : TIDE_PATH_IDLE;
    }
    queue_push((f & TIDE_PATH_ALIVE) != 0u, slot, want_l, off_l, &base_l, queue,
               &counters->next_count);
}
