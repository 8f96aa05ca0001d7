// Owen-scrambled Sobol points, after Burley 2020, "Practical Hash-based Owen Scrambling"
// (JCGT 9(4)): the first two Sobol dimensions (a (0, 2)-sequence), each scrambled by the
// hash-based nested uniform (Owen) scramble, the sample index shuffled by the same scramble.
// One call yields the four uniforms of one dimension group (rng.h: camera, light, BSDF per
// bounce) as two such 2D points, each with its own shuffle and scramble seeds, a hash of
// (seed, pixel, bounce, group): Burley's padding by shuffling, which decorrelates the pairs and
// groups (pbrt-v4's PaddedSobolSampler does the same). Two padded pairs rather than Sobol
// dimensions 1-4: every 2D sample a kernel takes (pixel jitter, point on a light, BSDF
// direction) is then a (0, 2)-sequence, and dimensions 0 and 1 need no loop over the index
// bits (dimension 1 by a subset transform below): a 24-column loop over a table of direction
// numbers kept PoCL from vectorizing generate, and unrolled it became vector code that stopped
// every stage's vectorization (measured with tests/vectorizer_check.py).
// Every value is a pure function of (seed, pixel, sample index, bounce, group), as rand4's are:
// any split of the sample indices renders, and merges into, the same image.
// The first 2^k indices of one pixel and group give, in each 2D point, a (0, k, 2)-net: one
// point in every elementary interval of area 2^-k (tested for k <= 10).
#ifndef TIDE_SHARED_SOBOL_H
#define TIDE_SHARED_SOBOL_H
#include "compat.h"
#include "rng.h"

// Bit reversal by swaps of halves (OpenCL 1.2 has no bit-reverse built-in); straight-line code
// that PoCL's vectorizer widens.
TIDE_FN uint reverse_bits32(uint x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

// Burley's Laine-Karras style permutation: on bit-reversed values, each step changes a bit only
// through the bits below it, so on the reversed value (most significant bit first) it is a
// nested uniform scramble: every bit is flipped by a hash of the bits above it.
TIDE_FN uint laine_karras_permutation(uint x, uint seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

TIDE_FN uint nested_uniform_scramble(uint x, uint seed) {
    return reverse_bits32(laine_karras_permutation(reverse_bits32(x), seed));
}

// Burley's hash_combine (boost's), for the per-dimension scramble seeds.
TIDE_FN uint sobol_hash_combine(uint seed, uint v) {
    return seed ^ (v + (seed << 6) + (seed >> 2));
}

// Sobol dimension 0 of point `index` as a 32-bit fraction: the van der Corput sequence.
TIDE_FN uint sobol_dimension0(uint index) {
    return reverse_bits32(index);
}

// Sobol dimension 1 (primitive polynomial x + 1): its direction number for index bit b has,
// counting from the top, bit t set iff binomial(b, t) is odd, i.e. iff t's bits are a subset
// of b's (Lucas). So fraction bit t is the parity of the index bits b that are supersets of t:
// a superset transform over the 5-bit positions, in 5 shift-and-xor steps, then reversed.
// Tested against the direction numbers of the Sobol recurrence.
TIDE_FN uint sobol_superset_parity(uint index) {
    uint w = index;
    w ^= (w >> 1) & 0x55555555u;
    w ^= (w >> 2) & 0x33333333u;
    w ^= (w >> 4) & 0x0f0f0f0fu;
    w ^= (w >> 8) & 0x00ff00ffu;
    w ^= (w >> 16) & 0x0000ffffu;
    return w;
}
TIDE_FN uint sobol_dimension1(uint index) {
    return reverse_bits32(sobol_superset_parity(index));
}

// One scrambled 2D Sobol point: the index shuffled with `shuffle`, each dimension scrambled
// with its own seed from `scramble`. nested_uniform_scramble(reverse_bits32(v), s) is
// reverse_bits32(laine_karras_permutation(v, s)) (the two inner reversals cancel), which saves
// four reversals per point: the values are those of the plain formulas (tested).
typedef struct {
    uint x, y;
} Uint2;
TIDE_FN Uint2 sobol_point2(uint index, uint shuffle, uint scramble) {
    uint i = nested_uniform_scramble(index, shuffle);
    Uint2 p;
    p.x = reverse_bits32(laine_karras_permutation(i, sobol_hash_combine(scramble, 0u)));
    p.y = reverse_bits32(
        laine_karras_permutation(sobol_superset_parity(i), sobol_hash_combine(scramble, 1u)));
    return p;
}

// The seeds of one dimension group, one word each: x and y shuffle and scramble its first
// pair, z and w its second. A different key from rand4's (the last word), so the two samplers'
// streams differ.
TIDE_FN Uint4 sobol_group_seeds(uint seed, uint pixel, uint bounce, uint group) {
    Uint4 k;
    k.x = pixel;
    k.y = seed;
    k.z = (bounce << 8) | group;
    k.w = 0x536f626cu;  // "Sobl"
    return pcg4d(k);
}

// The four scrambled Sobol values (32-bit fractions) of sample `sample` of one group: two 2D
// points, placed where the kernels take their 2D samples: (a, b) and (c, d), but for the light
// group, whose a picks a light and (b, c) is the point on it: (b, c) and (a, d).
TIDE_FN Uint4 sobol_bits4(uint seed, uint pixel, uint sample, uint bounce, uint group) {
    Uint4 g = sobol_group_seeds(seed, pixel, bounce, group);
    Uint2 p = sobol_point2(sample, g.x, g.y), q = sobol_point2(sample, g.z, g.w);
    int light = group == TIDE_RNG_LIGHT;
    Uint4 r;
    r.x = light ? q.x : p.x;
    r.y = light ? p.x : p.y;
    r.z = light ? p.y : q.x;
    r.w = q.y;
    return r;
}

// The same as rand4 (24 bits each, in [0, 1)), from the scrambled Sobol sequence.
TIDE_FN Rand4 sobol_rand4(uint seed, uint pixel, uint sample, uint bounce, uint group) {
    return rand4_of_bits(sobol_bits4(seed, pixel, sample, bounce, group));
}
#endif
