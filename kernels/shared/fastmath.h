// fast_exp, fast_log, fast_atan2, fast_acos and fast_erf in plain float arithmetic, so that PoCL
// vectorizes the loops that use them: its exp and log (native_ or not) stay calls that "cannot be
// vectorized" (measured with POCL_VECTORIZER_REMARKS=1 on the Phong shade kernel: vectorized x8
// only once they were gone). The polynomials are Cephes' expf, logf and atanf (S. Moshier),
// relative error about 1e-7 over the whole float range (tests/brdf_test.cpp checks them on the
// device and in C++ against the C library); branch-free, with selects for the special values.
// Included by compat.h after the bit helpers. The double build (TIDE_DOUBLE) uses the library's
// double functions instead.
#ifndef TIDE_SHARED_FASTMATH_H
#define TIDE_SHARED_FASTMATH_H

#ifdef TIDE_DOUBLE
#define fast_exp exp
#define fast_log log
#define fast_atan atan
#define fast_atan2 atan2
#define fast_erf erf
// acos x for x in [-1, 1] (clamped, as the float version).
TIDE_FN real fast_acos(real x) {
    return acos(fmin(fmax(x, -RL(1.0)), RL(1.0)));
}
#else

// e^x: 0 below -87.34 (the smallest normal), +inf above 88.72, NaN for NaN.
TIDE_FN float fast_exp(float x) {
    float xc = fmin(fmax(x, -87.3365f), 88.7228f);
    float n = floor(xc * 1.44269504088896341f + 0.5f);
    float r = xc - n * 0.693359375f;  // ln 2 in two parts: the first is exact in n
    r = r + n * 2.12194440e-4f;
    float p = 1.9875691500e-4f;
    p = p * r + 1.3981999507e-3f;
    p = p * r + 8.3334519073e-3f;
    p = p * r + 4.1665795894e-2f;
    p = p * r + 1.6666665459e-1f;
    p = p * r + 5.0000001201e-1f;
    float e = p * r * r + r + 1.0f;
    int ni = (int)n, h = ni >> 1;  // 2^n in two factors: n reaches 128 near the top
    float y = e * float_of_int_bits((h + 127) << 23) * float_of_int_bits((ni - h + 127) << 23);
    y = x < -87.3365f ? 0.0f : y;
    y = x > 88.7228f ? TIDE_INF : y;
    return x != x ? x : y;
}

// ln x: -inf at 0, NaN below 0 and for NaN, +inf at +inf; subnormals are scaled first.
TIDE_FN float fast_log(float x) {
    int sub = x < 1.17549435e-38f;
    float xs = sub ? x * 8388608.0f : x;  // 2^23
    int bits = int_bits_of_float(xs);
    int e = ((bits >> 23) & 0xff) - 126 - (sub ? 23 : 0);
    float m = float_of_int_bits((bits & 0x007fffff) | 0x3f000000);  // [0.5, 1)
    int low = m < 0.707106781186547524f;
    e = low ? e - 1 : e;
    m = low ? m + m - 1.0f : m - 1.0f;  // m - 1 in [sqrt(1/2) - 1, sqrt(2) - 1)
    float z = m * m;
    float p = 7.0376836292e-2f;
    p = p * m - 1.1514610310e-1f;
    p = p * m + 1.1676998740e-1f;
    p = p * m - 1.2420140846e-1f;
    p = p * m + 1.4249322787e-1f;
    p = p * m - 1.6668057665e-1f;
    p = p * m + 2.0000714765e-1f;
    p = p * m - 2.4999993993e-1f;
    p = p * m + 3.3333331174e-1f;
    float fe = (float)e;
    float y = p * m * z - 2.12194440e-4f * fe - 0.5f * z;
    float r = m + y + 0.693359375f * fe;
    r = x == 0.0f ? -TIDE_INF : r;
    r = x < 0.0f ? TIDE_INF - TIDE_INF : r;  // NaN
    r = x == TIDE_INF ? x : r;
    return x != x ? x : r;
}

// atan x (Cephes atanf: reduced to |t| <= tan(pi / 8) around 0, pi / 4 or pi / 2).
TIDE_FN float fast_atan(float x) {
    float ax = x < 0.0f ? -x : x;  // not fabs: a bit mask that LLVM's SLP pass packs (geometry.h)
    int big = ax > 2.414213562373095f, mid = ax > 0.4142135623730950f;
    float t = big ? -1.0f / ax : (mid ? (ax - 1.0f) / (ax + 1.0f) : ax);
    float base = big ? 0.5f * TIDE_PI : (mid ? 0.25f * TIDE_PI : 0.0f);
    float z = t * t;
    float p = 8.05374449538e-2f;
    p = p * z - 1.38776856032e-1f;
    p = p * z + 1.99777106478e-1f;
    p = p * z - 3.33329491539e-1f;
    return copysign(base + p * z * t + t, x);
}
// atan2(y, x) in [-pi, pi]; 0 at the origin.
TIDE_FN float fast_atan2(float y, float x) {
    float ax = x < 0.0f ? -x : x, ay = y < 0.0f ? -y : y;
    float hi = fmax(ax, ay), lo = fmin(ax, ay);
    float r = fast_atan(hi > 0.0f ? lo / hi : 0.0f);
    r = ay > ax ? 0.5f * TIDE_PI - r : r;
    r = x < 0.0f ? TIDE_PI - r : r;
    return copysign(r, y);
}
// acos x for x in [-1, 1] (clamped), accurate near +-1: sin from (1 - x)(1 + x).
TIDE_FN float fast_acos(float x) {
    float c = fmin(fmax(x, -1.0f), 1.0f);
    return fast_atan2(sqrt((1.0f - c) * (1.0f + c)), c);
}
// erf x from the Chebyshev fit of erfc in Press et al., Numerical Recipes (erfc's fractional
// error below 1.2e-7, so erf's absolute error is too), on fast_exp; PoCL's erf is a call that
// kept the Gaussian pixel filter's generate kernel scalar.
TIDE_FN float fast_erf(float x) {
    float z = x < 0.0f ? -x : x;
    float t = 1.0f / (1.0f + 0.5f * z);
    float p = 0.17087277f;
    p = -0.82215223f + t * p;
    p = 1.48851587f + t * p;
    p = -1.13520398f + t * p;
    p = 0.27886807f + t * p;
    p = -0.18628806f + t * p;
    p = 0.09678418f + t * p;
    p = 0.37409196f + t * p;
    p = 1.00002368f + t * p;
    p = -1.26551223f + t * p;
    float r = 1.0f - t * fast_exp(p - z * z);
    return x < 0.0f ? -r : r;
}
#endif  // TIDE_DOUBLE
#endif
