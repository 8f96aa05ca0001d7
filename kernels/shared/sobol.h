// Owen-scrambled Sobol points, after Burley 2020, "Practical Hash-based Owen Scrambling"
// (JCGT 9(4)): the first four Sobol dimensions from their direction numbers, each scrambled by
// a hash-based nested uniform (Owen) scramble, the sample index shuffled by the same scramble.
// One call yields the four uniforms of one dimension group (rng.h: camera, light, BSDF per
// bounce); every group has its own seeds, a hash of (seed, pixel, bounce, group), which
// decorrelates the groups (Burley's padding by shuffling). Every value is a pure function of
// (seed, pixel, sample index, bounce, group), as rand4's are: any split of the sample indices
// renders, and merges into, the same image.
// The first 2^k indices of one pixel and group give, in dims (0, 1), a (0, k, 2)-net: one point
// in every elementary interval of area 2^-k (tested for k <= 10).
#ifndef TIDE_SHARED_SOBOL_H
#define TIDE_SHARED_SOBOL_H
#include "compat.h"
#include "rng.h"

#ifdef __OPENCL_C_VERSION__
#define TIDE_SOBOL_TABLE __constant
#else
#define TIDE_SOBOL_TABLE static const
#endif

// Direction numbers v_1..v_32 of dimensions 1 to 4 (Joe and Kuo 2008; dimension 1 is the van
// der Corput sequence), the table of Burley's listing. Bit b of the index selects column b.
TIDE_SOBOL_TABLE uint tide_sobol_directions[4][32] = {
    {0x80000000u, 0x40000000u, 0x20000000u, 0x10000000u, 0x08000000u, 0x04000000u, 0x02000000u,
     0x01000000u, 0x00800000u, 0x00400000u, 0x00200000u, 0x00100000u, 0x00080000u, 0x00040000u,
     0x00020000u, 0x00010000u, 0x00008000u, 0x00004000u, 0x00002000u, 0x00001000u, 0x00000800u,
     0x00000400u, 0x00000200u, 0x00000100u, 0x00000080u, 0x00000040u, 0x00000020u, 0x00000010u,
     0x00000008u, 0x00000004u, 0x00000002u, 0x00000001u},
    {0x80000000u, 0xc0000000u, 0xa0000000u, 0xf0000000u, 0x88000000u, 0xcc000000u, 0xaa000000u,
     0xff000000u, 0x80800000u, 0xc0c00000u, 0xa0a00000u, 0xf0f00000u, 0x88880000u, 0xcccc0000u,
     0xaaaa0000u, 0xffff0000u, 0x80008000u, 0xc000c000u, 0xa000a000u, 0xf000f000u, 0x88008800u,
     0xcc00cc00u, 0xaa00aa00u, 0xff00ff00u, 0x80808080u, 0xc0c0c0c0u, 0xa0a0a0a0u, 0xf0f0f0f0u,
     0x88888888u, 0xccccccccu, 0xaaaaaaaau, 0xffffffffu},
    {0x80000000u, 0xc0000000u, 0x60000000u, 0x90000000u, 0xe8000000u, 0x5c000000u, 0x8e000000u,
     0xc5000000u, 0x68800000u, 0x9cc00000u, 0xee600000u, 0x55900000u, 0x80680000u, 0xc09c0000u,
     0x60ee0000u, 0x90550000u, 0xe8808000u, 0x5cc0c000u, 0x8e606000u, 0xc5909000u, 0x6868e800u,
     0x9c9c5c00u, 0xeeee8e00u, 0x5555c500u, 0x8000e880u, 0xc0005cc0u, 0x60008e60u, 0x9000c590u,
     0xe8006868u, 0x5c009c9cu, 0x8e00eeeeu, 0xc5005555u},
    {0x80000000u, 0xc0000000u, 0x20000000u, 0x50000000u, 0xf8000000u, 0x74000000u, 0xa2000000u,
     0x93000000u, 0xd8800000u, 0x25400000u, 0x59e00000u, 0xe6d00000u, 0x78080000u, 0xb40c0000u,
     0x82020000u, 0xc3050000u, 0x208f8000u, 0x51474000u, 0xfbea2000u, 0x75d93000u, 0xa0858800u,
     0x914e5400u, 0xdbe79e00u, 0x25db6d00u, 0x58800080u, 0xe54000c0u, 0x79e00020u, 0xb6d00050u,
     0x800800f8u, 0xc00c0074u, 0x200200a2u, 0x50050093u}};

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

// Dimension d (0..3) of Sobol point `index`, unscrambled: the XOR of the direction numbers of
// the index's set bits. A fixed trip count (unrolled) keeps the work-item loop vectorizable.
TIDE_FN uint sobol_dimension(uint index, uint d) {
    uint x = 0u;
    for (uint bit = 0u; bit < 32u; ++bit)
        x ^= (0u - ((index >> bit) & 1u)) & tide_sobol_directions[d][bit];
    return x;
}

// The seeds of one dimension group: h.x shuffles the index, h.y keys the four dimensions'
// scrambles. A different key from rand4's (the last word), so the two samplers' streams differ.
TIDE_FN Uint4 sobol_group_seeds(uint seed, uint pixel, uint bounce, uint group) {
    Uint4 k;
    k.x = pixel;
    k.y = seed;
    k.z = (bounce << 8) | group;
    k.w = 0x536f626cu;  // "Sobl"
    return pcg4d(k);
}

// Four scrambled Sobol values (32 bits each) of sample `sample` of one group.
TIDE_FN Uint4 sobol_bits4(uint seed, uint pixel, uint sample, uint bounce, uint group) {
    Uint4 g = sobol_group_seeds(seed, pixel, bounce, group);
    uint index = nested_uniform_scramble(sample, g.x);
    Uint4 r;
    r.x = nested_uniform_scramble(sobol_dimension(index, 0u), sobol_hash_combine(g.y, 0u));
    r.y = nested_uniform_scramble(sobol_dimension(index, 1u), sobol_hash_combine(g.y, 1u));
    r.z = nested_uniform_scramble(sobol_dimension(index, 2u), sobol_hash_combine(g.y, 2u));
    r.w = nested_uniform_scramble(sobol_dimension(index, 3u), sobol_hash_combine(g.y, 3u));
    return r;
}

// The same as rand4 (24 bits each, in [0, 1)), from the scrambled Sobol sequence.
TIDE_FN Rand4 sobol_rand4(uint seed, uint pixel, uint sample, uint bounce, uint group) {
    Uint4 h = sobol_bits4(seed, pixel, sample, bounce, group);
    Rand4 r;
    r.a = u01_of_bits(h.x);
    r.b = u01_of_bits(h.y);
    r.c = u01_of_bits(h.z);
    r.d = u01_of_bits(h.w);
    return r;
}
#endif
