// Modified Phong (Lafortune and Willems 1994), energy conserving for kd + ks <= 1:
//   f = kd / pi + ks (a + 2) / (2 pi) cos^a(alpha),  alpha = angle(wi, reflect(wo, n)).
// Sampling mixes the specular lobe, density (a + 1) / (2 pi) cos^a(alpha) over the sphere
// (lobe samples below the surface are lost, not redrawn), with cosine-weighted diffuse
// sampling, picked by the luminance of ks against kd. Exponents above
// TIDE_PHONG_DELTA_EXPONENT make the lobe a mirror (delta).
#ifndef TIDE_SHARED_BRDF_PHONG_H
#define TIDE_SHARED_BRDF_PHONG_H
#include "brdf_common.h"
#include "sampling.h"

// The lecture's slip, kept only to prove that the chi-square test catches it: with
// TIDE_TEST_WRONG_PHONG_PDF the sampler claims the BRDF's normalisation (a + 2) / (2 pi) as
// its density. Never defined outside the tests.
#ifdef TIDE_TEST_WRONG_PHONG_PDF
#define TIDE_PHONG_PDF_NORM(a) ((a) + 2.0f)
#else
#define TIDE_PHONG_PDF_NORM(a) ((a) + 1.0f)
#endif

TIDE_FN float phong_spec_prob(BrdfParams m) {
    float ls = luminance(m.ks), ld = luminance(m.kd);
    return ls + ld > 0.0f ? ls / (ls + ld) : 0.0f;
}
TIDE_FN int phong_is_delta(BrdfParams m) {
    return m.exponent >= TIDE_PHONG_DELTA_EXPONENT;
}

// cos^a(alpha), alpha the angle between wi and reflect(wo), or 0 beyond 90 degrees; sin^2
// from a cross product, exact near the mirror direction. Symmetric in (wo, wi), also in
// rounding: the pair is put in a canonical order first, so eval is exactly reciprocal.
TIDE_FN float phong_lobe(float a, Vec3 wo, Vec3 wi) {
    int swap = wi.z > wo.z || (wi.z == wo.z && wi.x > wo.x);
    Vec3 p = v_select(swap, wi, wo), q = v_select(swap, wo, wi);
    Vec3 r = reflect_z(p);
    return v_dot(q, r) > 0.0f ? pow_cos(v_length2(v_cross(q, r)), a) : 0.0f;
}

TIDE_FN Vec3 phong_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return vec3(0.0f, 0.0f, 0.0f);
    float a = m.exponent;
    float spec =
        phong_is_delta(m) ? 0.0f : (a + 2.0f) * (0.5f * TIDE_INV_PI) * phong_lobe(a, wo, wi);
    return v_scale(v_add(v_scale(m.kd, TIDE_INV_PI), v_scale(m.ks, spec)), wi.z);
}

TIDE_FN float phong_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    float a = m.exponent, ps = phong_spec_prob(m);
    float spec = phong_is_delta(m)
                     ? 0.0f
                     : TIDE_PHONG_PDF_NORM(a) * (0.5f * TIDE_INV_PI) * phong_lobe(a, wo, wi);
    return ps * spec + (1.0f - ps) * wi.z * TIDE_INV_PI;
}

TIDE_FN BrdfSample phong_sample(BrdfParams m, Vec3 wo, float u1, float u2, float u3) {
    BrdfSample s = brdf_sample_none();
    if (wo.z <= 0.0f) return s;
    float ps = phong_spec_prob(m);
    Vec3 r = reflect_z(wo);
    if (u3 < ps && phong_is_delta(m)) {
        s.wi = r;
        s.weight = v_scale(m.ks, 1.0f / ps);
        s.pdf = ps;
        s.lobe = TIDE_LOBE_REFLECT | TIDE_LOBE_DELTA;
        return s;
    }
    if (u3 < ps) {
        // cos(alpha) = u^(1 / (a + 1)), in log form for huge exponents.
        float y = fast_log(1.0f - u1) / (m.exponent + 1.0f);
        s.wi = direction_around(r, one_minus_exp(2.0f * y), fast_exp(y), 2.0f * TIDE_PI * u2);
    } else {
        s.wi = sample_cosine_hemisphere(u1, u2);
    }
    return reflection_sample(s.wi, phong_eval(m, wo, s.wi), phong_pdf(m, wo, s.wi));
}
#endif
