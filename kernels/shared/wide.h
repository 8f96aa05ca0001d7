// W-wide vectors of `real` inside one work-item, in both languages, for the wide BVH's box
// tests (bvh.h). PoCL never vectorizes traversal across work-items ("loop control flow is not
// understood by vectorizer", docs/pocl.md), so the SIMD has to be in the code: OpenCL C's
// float8 (float4 for W = 4), GCC/Clang vector extensions in C++ (the native bench baseline and
// the tests). Both lower to the same AVX compares, mins and maxes.
#ifndef TIDE_SHARED_WIDE_H
#define TIDE_SHARED_WIDE_H
#include "compat.h"

// Children per BVH node and lanes per vector: 8 or 4 (8 measured faster: docs/pocl.md,
// Traversal).
#ifndef TIDE_BVH_WIDTH
#define TIDE_BVH_WIDTH 8
#endif
#if TIDE_BVH_WIDTH != 8 && TIDE_BVH_WIDTH != 4
#error "TIDE_BVH_WIDTH must be 4 or 8"
#endif

#define TIDE_CAT_(a, b) a##b
#define TIDE_CAT(a, b) TIDE_CAT_(a, b)

#ifdef __OPENCL_C_VERSION__
#define TIDE_WVLOAD TIDE_CAT(vload, TIDE_BVH_WIDTH)
#define TIDE_WVSTORE TIDE_CAT(vstore, TIDE_BVH_WIDTH)
typedef TIDE_CAT(int, TIDE_BVH_WIDTH) wint;
#ifdef TIDE_DOUBLE
typedef TIDE_CAT(double, TIDE_BVH_WIDTH) wreal;
typedef TIDE_CAT(long, TIDE_BVH_WIDTH) wmask;  // what comparing two wreal gives
#define wmask_to_int TIDE_CAT(convert_int, TIDE_BVH_WIDTH)
TIDE_FN wreal wload(TIDE_GLOBAL const float* p) {
    return TIDE_CAT(convert_double, TIDE_BVH_WIDTH)(TIDE_WVLOAD(0, p));
}
#else
typedef TIDE_CAT(float, TIDE_BVH_WIDTH) wreal;
typedef wint wmask;
#define wmask_to_int(m) (m)
TIDE_FN wreal wload(TIDE_GLOBAL const float* p) {
    return TIDE_WVLOAD(0, p);
}
#endif
TIDE_FN wreal wsplat(real x) {
    return (wreal)(x);
}
TIDE_FN void wstore(wreal v, real* p) {
    TIDE_WVSTORE(v, 0, p);
}
// Bit i set where lane i of m is true (-1).
TIDE_FN uint wbits(wmask m) {
#if TIDE_BVH_WIDTH == 8
    int8 b = wmask_to_int(m) & (int8)(1, 2, 4, 8, 16, 32, 64, 128);
    int4 b4 = b.lo | b.hi;
#else
    int4 b4 = wmask_to_int(m) & (int4)(1, 2, 4, 8);
#endif
    int2 b2 = b4.lo | b4.hi;
    return (uint)(b2.x | b2.y);
}
// Index of the lowest set bit of a nonzero x (OpenCL 1.2 has clz, not ctz).
TIDE_FN uint lowest_bit(uint x) {
    return 31u - clz(x & (0u - x));
}
#else
// Passing these by value changes the ABI without AVX (GCC's -Wpsabi); all are inlined.
#pragma GCC diagnostic ignored "-Wpsabi"
#if defined(__AVX__) || defined(__SSE__)
#include <immintrin.h>  // movemask: the native baseline is built with -march=native
#endif
typedef float wreal __attribute__((vector_size(4 * TIDE_BVH_WIDTH)));
typedef int wmask __attribute__((vector_size(4 * TIDE_BVH_WIDTH)));
TIDE_FN wreal wload(const float* p) {
    wreal v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
TIDE_FN wreal wsplat(float x) {
    return wreal{} + x;
}
TIDE_FN void wstore(wreal v, float* p) {
    std::memcpy(p, &v, sizeof v);
}
TIDE_FN uint wbits(wmask m) {
#if defined(__AVX__) && TIDE_BVH_WIDTH == 8
    return (uint)_mm256_movemask_ps((__m256)m);
#elif defined(__SSE__) && TIDE_BVH_WIDTH == 4
    return (uint)_mm_movemask_ps((__m128)m);
#else
    uint b = 0u;
    for (int i = 0; i < TIDE_BVH_WIDTH; ++i) b |= (uint)(m[i] & 1) << i;
    return b;
#endif
}
TIDE_FN uint lowest_bit(uint x) {
    return (uint)__builtin_ctz(x);
}
#endif

// Lane-wise min and max as compare and select: no NaN handling (the slab test makes none), so
// each is one instruction where OpenCL's fmin/fmax would cost three on x86.
TIDE_FN wreal wmin(wreal a, wreal b) {
    return a < b ? a : b;
}
TIDE_FN wreal wmax(wreal a, wreal b) {
    return a > b ? a : b;
}
#endif
