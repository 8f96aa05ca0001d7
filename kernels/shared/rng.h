// Counter-based random numbers: every value is a pure function of (seed, pixel, sample index,
// bounce, dimension group), so a sample's path does not depend on which work-item or wave ran it.
// pcg4d (Jarzynski and Olano 2020, "Hash Functions for GPU Rendering") is a bijection on 4 x 32
// bits: distinct keys never collide, and one call yields four decorrelated uints.
#ifndef TIDE_SHARED_RNG_H
#define TIDE_SHARED_RNG_H
#include "compat.h"

typedef struct {
    uint x, y, z, w;
} Uint4;

TIDE_FN Uint4 pcg4d(Uint4 v) {
    v.x = v.x * 1664525u + 1013904223u;
    v.y = v.y * 1664525u + 1013904223u;
    v.z = v.z * 1664525u + 1013904223u;
    v.w = v.w * 1664525u + 1013904223u;
    v.x += v.y * v.w;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    v.w += v.y * v.z;
    v.x ^= v.x >> 16;
    v.y ^= v.y >> 16;
    v.z ^= v.z >> 16;
    v.w ^= v.w >> 16;
    v.x += v.y * v.w;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    v.w += v.y * v.z;
    return v;
}

// Dimension groups: each bounce draws up to four uniforms per group.
#define TIDE_RNG_CAMERA 0u  // pixel jitter (x, y)
#define TIDE_RNG_LIGHT 1u   // light pick, point on light (b1, b2)
#define TIDE_RNG_BSDF 2u    // BSDF sample (u1, u2), Russian roulette
#define TIDE_RNG_MASK 3u    // a mask's choice: cross or scatter (TIDE_MASK, mask.h)
#define TIDE_RNG_BLEND 4u   // a blend's choice of component (TIDE_BLEND, blend.h)

// Four uniforms in [0, 1) for one (seed, pixel, sample, bounce, group) key. 24 bits each, so
// 1 - u is exact and never 0.
typedef struct {
    float a, b, c, d;
} Rand4;
TIDE_FN float u01_of_bits(uint h) {
    return (float)(h >> 8) * (1.0f / 16777216.0f);
}
TIDE_FN Rand4 rand4_of_bits(Uint4 h) {
    Rand4 r;
    r.a = u01_of_bits(h.x);
    r.b = u01_of_bits(h.y);
    r.c = u01_of_bits(h.z);
    r.d = u01_of_bits(h.w);
    return r;
}
TIDE_FN Rand4 rand4(uint seed, uint pixel, uint sample, uint bounce, uint group) {
    Uint4 k;
    k.x = pixel;
    k.y = sample;
    k.z = seed;
    k.w = (bounce << 8) | group;
    return rand4_of_bits(pcg4d(k));
}
#endif
