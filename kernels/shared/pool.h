// The path pool's schedule (docs/architecture.md, "Path pool"): which linear samples
// j = sample * npix + pixel (pixel of the crop window) a slot traces within a chunk
// [begin, end) of the render, and in which order.
//
// A pool of groups x layers slots: slot s, of group g = s % groups and layer l = s / groups,
// owns the pixels g, g + groups, g + 2 groups, ... (below npix) on the sample rows l, l + layers,
// l + 2 layers, ... and traces them row by row, pixel by pixel. It adds its samples into film
// layer l (film[l * npix + pixel]), which no other slot writes: the film is added to without
// atomics, and the sample a slot takes next is a function of the one it finished, not of
// timing. The host sums the layers (exact integers) when it reads the film.
#ifndef TIDE_SHARED_POOL_H
#define TIDE_SHARED_POOL_H
#include "compat.h"

#define TIDE_POOL_DONE (~(ulong)0)  // the slot has no sample left in the chunk

// The pool's shape and the chunk, a kernel argument (the host's layout is the same: 32 bytes).
typedef struct {
    ulong begin, end;     // the chunk: linear samples [begin, end)
    uint groups, layers;  // the pool: groups x layers slots
    uint npix;            // pixels of the crop window
    uint pad;
} PoolChunk;

// Group and layer of a slot (the remainder from the quotient, for Oclgrind:
// shared/generate_path.h).
TIDE_FN uint pool_layer(PoolChunk c, uint slot) {
    return slot / c.groups;
}
TIDE_FN uint pool_group(PoolChunk c, uint slot) {
    return slot - pool_layer(c, slot) * c.groups;
}

// The slot's first sample of the chunk, or TIDE_POOL_DONE when it has none.
TIDE_FN ulong pool_first(PoolChunk c, uint slot) {
    uint g = pool_group(c, slot), l = pool_layer(c, slot);
    ulong row = c.begin / c.npix;
    uint p0 = (uint)(c.begin - row * c.npix);
    uint lag = (l + c.layers - (uint)(row % c.layers)) % c.layers;  // rows to the slot's next
    uint p = g;
    if (lag == 0u && p0 > g) {  // on one of its rows, past its first pixel
        p = g + (p0 - g + c.groups - 1u) / c.groups * c.groups;
        if (p >= c.npix) {
            lag = c.layers;
            p = g;
        }
    }
    ulong j = (row + lag) * c.npix + p;
    return j < c.end ? j : TIDE_POOL_DONE;
}

// The slot's sample after its sample of row `row` (the sample index) at crop-window pixel
// `pixel`, or TIDE_POOL_DONE: the next of its pixels on that row, else its first pixel on its
// next row. Multiplications only, no 64-bit division: regenerate calls it per ended path.
TIDE_FN ulong pool_after(PoolChunk c, uint slot, uint row, uint pixel) {
    ulong r = row;
    uint p = pixel + c.groups;
    if (p >= c.npix) {
        p = pool_group(c, slot);
        r += c.layers;
    }
    ulong j = r * c.npix + p;
    return j < c.end ? j : TIDE_POOL_DONE;
}
#endif
