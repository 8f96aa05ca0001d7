// One header, two languages: the shared headers in kernels/shared/ compile as OpenCL C 1.2 (inside
// the stage kernels) and as C++17 (inside the host, the unit tests and the native bench baseline).
// This file maps the few things that differ. Everything else in kernels/shared/ is plain C that
// both compilers accept: structs of scalars (never float3 in a shared layout), `TIDE_FN` functions.
//
// Math protocol: `fast_*` are the functions where OpenCL's native_* accuracy is enough (directions,
// sampling, shading); they keep PoCL's work-item loops vectorizable (see docs/pocl.md).
// fast_exp and fast_log are Tide's own (fastmath.h), the same code in both languages: PoCL's
// exp and log, native or not, are calls its vectorizer cannot widen. Plain
// sqrt/fmin/fmax/fabs/copysign/floor are used where exact IEEE results matter (intersection).
//
// Precision protocol: `real` is the kernels' arithmetic type (Vec3, geometry, intersection,
// BRDFs, sampling, lights, the path state's geometry and radiance): float, or double in the
// reference build with -DTIDE_DOUBLE (`tide render --precision double`; OpenCL only, needs
// cl_khr_fp64). Floating literals in real arithmetic are written RL(1.5), never 1.5f: an OpenCL
// builtin given a double and a float is ambiguous, and an inexact float constant would cap the
// double build's accuracy. RL takes a literal only (it pastes the f suffix). Input data stays
// float in memory and is widened where it is read: the scene buffers (triangles, vertex
// normals and uvs, BVH nodes, the material, light, light-BVH and texture tables), the Camera
// and LightInfo structs, the film (64-bit integers). Random numbers stay float too (24-bit
// uniforms, exact in both), so both builds trace the same samples. Under TIDE_DOUBLE the
// fast_* functions are the precise double library ones: the double build is the reference,
// its speed and vectorization do not matter; the float build is the same code as before.
#ifndef TIDE_SHARED_COMPAT_H
#define TIDE_SHARED_COMPAT_H

#ifdef TIDE_DOUBLE
#ifndef __OPENCL_C_VERSION__
#error "TIDE_DOUBLE is for the OpenCL kernels; the shared headers compile as C++ in float"
#endif
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
typedef double real;
typedef double2 real2;
typedef long real_int;  // an integer of real's width (the ray offset counts ULPs in it)
#define RL(x) x
#else
typedef float real;
#ifdef __OPENCL_C_VERSION__
typedef float2 real2;
#endif
typedef int real_int;
#define RL(x) x##f
#endif

// TIDE_NO_CONTRACT, first in a block: no contraction of a * b + c into an FMA in that block.
#ifdef __OPENCL_C_VERSION__
#define TIDE_NO_CONTRACT _Pragma("OPENCL FP_CONTRACT OFF")
#elif defined(__clang__)
#define TIDE_NO_CONTRACT _Pragma("STDC FP_CONTRACT OFF")
#else
#define TIDE_NO_CONTRACT  // GCC contracts only with -mfma, which the host build does not use
#endif

#ifdef __OPENCL_C_VERSION__
// Always inlined: PoCL vectorizes a work-item loop only when no call is left in it, and LLVM's
// inliner gives up on the larger BRDF functions (measured: the Phong, plastic and rough plastic
// shade kernels vectorized x8 only with this).
// Oclgrind 21.10 cannot run the llvm.experimental.noalias.scope.decl calls that inlining leaves
// in these kernels (measured: shade_lambert fails to load), so the host builds for it with
// TIDE_NO_INLINE: the same code as calls, which it checks the same way.
#ifdef TIDE_NO_INLINE
#define TIDE_FN static inline __attribute__((noinline))
#else
#define TIDE_FN static inline __attribute__((always_inline))
#endif
#define TIDE_GLOBAL __global
#ifdef TIDE_DOUBLE
#define fast_sqrt sqrt
#define fast_rsqrt rsqrt
#define fast_sin sin
#define fast_cos cos
#define int_bits_of_real as_long
#define real_of_int_bits as_double
#else
#define fast_sqrt native_sqrt
#define fast_rsqrt native_rsqrt
#define fast_sin native_sin
#define fast_cos native_cos
#define int_bits_of_real as_int
#define real_of_int_bits as_float
#endif
#define bits_of_float as_uint
#define float_of_bits as_float
#define int_bits_of_float as_int
#define float_of_int_bits as_float
TIDE_FN long sat_add_long(long a, long b) {
    return add_sat(a, b);
}
#else
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
typedef uint32_t uint;
typedef uint64_t ulong;
#define TIDE_FN static inline
#define TIDE_GLOBAL
using std::copysign;
using std::fabs;
using std::floor;
using std::fmax;
using std::fmin;
using std::sqrt;
TIDE_FN float fast_sqrt(float x) {
    return std::sqrt(x);
}
TIDE_FN float fast_rsqrt(float x) {
    return 1.0f / std::sqrt(x);
}
TIDE_FN float fast_sin(float x) {
    return std::sin(x);
}
TIDE_FN float fast_cos(float x) {
    return std::cos(x);
}
TIDE_FN uint bits_of_float(float f) {
    uint u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}
TIDE_FN float float_of_bits(uint u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}
TIDE_FN int int_bits_of_float(float f) {
    return (int)bits_of_float(f);
}
TIDE_FN float float_of_int_bits(int i) {
    return float_of_bits((uint)i);
}
#define int_bits_of_real int_bits_of_float
#define real_of_int_bits float_of_int_bits
TIDE_FN int64_t sat_add_long(int64_t a, int64_t b) {
    int64_t r;
    if (__builtin_add_overflow(a, b, &r))
        return b > 0 ? std::numeric_limits<int64_t>::max() : std::numeric_limits<int64_t>::min();
    return r;
}
#endif

#define TIDE_PI RL(3.14159265358979323846)
#define TIDE_INV_PI RL(0.31830988618379067154)
#define TIDE_INF (RL(1.0) / RL(0.0))

// NaN/Inf test on the bits: -cl-fast-relaxed-math (and -ffast-math) may assume isnan() is false.
#ifdef TIDE_DOUBLE
TIDE_FN int is_finite_bits(real x) {
    return (as_ulong(x) & 0x7ff0000000000000ul) != 0x7ff0000000000000ul;
}
#else
TIDE_FN int is_finite_bits(float x) {
    return (bits_of_float(x) & 0x7f800000u) != 0x7f800000u;
}
#endif

#include "fastmath.h"

#endif
