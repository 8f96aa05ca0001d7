// Test kernels for the BRDF models: they call exactly the functions the shade kernels call.
// Built by tests/brdf_test.cpp (with -DTIDE_TEST_WRONG_PHONG_PDF for the negative control).
#include "shared/brdf.h"
#include "shared/material.h"
#include "shared/rng.h"

// Each test kernel reads its material as the shade kernels do (material_params): a one-row
// material table `mat` (a rough plastic's coat table or a principled's parameter table after
// it) and its type word.

// n samples of one (material, wo): wi, weight, pdf and lobe from brdf_sample, and pdf(wo, wi)
// and eval(wo, wi) recomputed for the consistency check.
__kernel void sample_brdf(__global const float* restrict mat, uint word, float wox, float woy,
                          float woz, uint seed, uint n, __global float* restrict wi,
                          __global float* restrict weight, __global float* restrict pdf,
                          __global uint* restrict lobe, __global float* restrict pdf_again,
                          __global float* restrict eval) {
    uint i = get_global_id(0);
    if (i >= n) return;
    BrdfParams m = material_params(mat, 1u, word, 0u);
    Vec3 wo = vec3(wox, woy, woz);
    Rand4 r = rand4(seed, i, 0u, 0u, TIDE_RNG_BSDF);
    BrdfSample s = brdf_sample(m, wo, r.a, r.b, r.c);
    Vec3 f = brdf_eval(m, wo, s.wi);
    wi[3 * i] = s.wi.x;
    wi[3 * i + 1] = s.wi.y;
    wi[3 * i + 2] = s.wi.z;
    weight[3 * i] = s.weight.x * s.eta * s.eta;  // radiance scaling through glass taken out
    weight[3 * i + 1] = s.weight.y * s.eta * s.eta;
    weight[3 * i + 2] = s.weight.z * s.eta * s.eta;
    pdf[i] = s.pdf;
    lobe[i] = s.lobe;
    pdf_again[i] = brdf_pdf(m, wo, s.wi);
    eval[3 * i] = f.x;
    eval[3 * i + 1] = f.y;
    eval[3 * i + 2] = f.z;
}

// eval and pdf at given directions (pdf integration, reciprocity).
__kernel void eval_brdf(__global const float* restrict mat, uint word, uint n,
                        __global const float* restrict wo, __global const float* restrict wi,
                        __global float* restrict eval, __global float* restrict pdf) {
    uint i = get_global_id(0);
    if (i >= n) return;
    BrdfParams m = material_params(mat, 1u, word, 0u);
    Vec3 o = vec3(wo[3 * i], wo[3 * i + 1], wo[3 * i + 2]);
    Vec3 d = vec3(wi[3 * i], wi[3 * i + 1], wi[3 * i + 2]);
    Vec3 f = brdf_eval(m, o, d);
    eval[3 * i] = f.x;
    eval[3 * i + 1] = f.y;
    eval[3 * i + 2] = f.z;
    pdf[i] = brdf_pdf(m, o, d);
}

TIDE_FN Vec3 random_direction(float u1, float u2) {
    float z = 1.0f - 2.0f * u1, r = sqrt(fmax(0.0f, 1.0f - z * z)), phi = 2.0f * TIDE_PI * u2;
    return vec3(r * cos(phi), r * sin(phi), z);
}
TIDE_FN int bad(float x) {
    return !is_finite_bits(x) || x < 0.0f;
}
TIDE_FN int bad3(Vec3 v) {
    return bad(v.x) || bad(v.y) || bad(v.z);
}

// Random (wo, wi, parameters) of one model, many near-grazing; out[i] != 0 flags a NaN, Inf
// or negative value from eval, pdf or sample. `coat`: a rough plastic's coat table (a
// principled's parameter table for those types).
__kernel void stress_brdf(uint type, uint seed, uint n, __global const float* restrict coat,
                          __global uint* restrict out) {
    uint i = get_global_id(0);
    if (i >= n) return;
    Rand4 a = rand4(seed, i, 0u, 0u, 0u), b = rand4(seed, i, 0u, 1u, 0u);
    Rand4 c = rand4(seed, i, 0u, 2u, 0u);
    BrdfParams m;
    m.type = type;
    m.flags = (b.d < 0.5f ? TIDE_BRDF_F_CONDUCTOR : 0u) | (c.d < 0.5f ? TIDE_BRDF_F_BECKMANN : 0u) |
              (c.c < 0.5f ? TIDE_BRDF_F_UNIFORM : 0u);
    m.kd = vec3(a.a, a.b, a.c);
    m.ks = vec3(1.0f - a.a, 1.0f - a.b, 1.0f - a.c);
    m.eta = vec3(0.1f + 3.0f * b.a, 0.1f + 3.0f * b.b, 0.1f + 3.0f * b.c);
    m.k = vec3(10.0f * c.a, 10.0f * c.b, 5.0f * c.c);
    m.exponent = exp(a.d * log(1e6f));      // 1 .. 1e6
    m.ax = exp(log(1e-4f) * (1.0f - b.a));  // 1e-4 .. 1
    m.ay = exp(log(1e-4f) * (1.0f - b.b));
    m.ior = 1.0f + 2.0f * c.a;
    m.coat = coat;
    Vec3 wo = random_direction(b.c, c.b), wi = random_direction(c.c, a.d);
    // A third of the pairs within 1e-3 of the horizon.
    if (b.d < 0.33f) wo.z *= 1e-3f;
    if (c.d < 0.33f) wi.z *= 1e-3f;
    wo = v_scale(wo, 1.0f / sqrt(v_length2(wo)));
    wi = v_scale(wi, 1.0f / sqrt(v_length2(wi)));
    BrdfSample s = brdf_sample(m, wo, a.b, b.a, c.d);
    uint f = 0u;
    f |= bad3(brdf_eval(m, wo, wi)) ? 1u : 0u;
    f |= bad(brdf_pdf(m, wo, wi)) ? 2u : 0u;
    f |= bad3(s.weight) || bad(s.pdf) || !is_finite_bits(s.wi.x) || !is_finite_bits(s.wi.y) ||
                 !is_finite_bits(s.wi.z)
             ? 4u
             : 0u;
    out[i] = f;
}

// fast_exp and fast_log (shared/fastmath.h) of each x, as the kernels compute them.
__kernel void fast_math(uint n, __global const float* restrict x, __global float* restrict e,
                        __global float* restrict l) {
    uint i = get_global_id(0);
    if (i >= n) return;
    e[i] = fast_exp(x[i]);
    l[i] = fast_log(x[i]);
}
