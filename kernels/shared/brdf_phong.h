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

// The slip of the lecture (Bikker, "BRDFs", docs/brdfs.md), kept only to prove that the
// chi-square test catches it: with TIDE_TEST_WRONG_PHONG_PDF the sampler claims the BRDF's
// normalisation (a + 2) / (2 pi) as its density. Never defined outside the tests.
#ifdef TIDE_TEST_WRONG_PHONG_PDF
#define TIDE_PHONG_PDF_NORM(a) ((a) + RL(2.0))
#else
#define TIDE_PHONG_PDF_NORM(a) ((a) + RL(1.0))
#endif

TIDE_FN real phong_spec_prob(BrdfParams m) {
    real ls = luminance(m.ks), ld = luminance(m.kd);
    return ls + ld > RL(0.0) ? ls / (ls + ld) : RL(0.0);
}
TIDE_FN int phong_is_delta(BrdfParams m) {
    return m.exponent >= TIDE_PHONG_DELTA_EXPONENT;
}

// cos^a(alpha), alpha the angle between wi and reflect(wo), or 0 beyond 90 degrees; sin^2
// from a cross product, exact near the mirror direction. Symmetric in (wo, wi), also in
// rounding: the pair is put in a canonical order first, so eval is exactly reciprocal.
TIDE_FN real phong_lobe(real a, Vec3 wo, Vec3 wi) {
    int swap = wi.z > wo.z || (wi.z == wo.z && wi.x > wo.x);
    Vec3 p = v_select(swap, wi, wo), q = v_select(swap, wo, wi);
    Vec3 r = reflect_z(p);
    return v_dot(q, r) > RL(0.0) ? pow_cos(v_length2(v_cross(q, r)), a) : RL(0.0);
}

TIDE_FN Vec3 phong_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= RL(0.0) || wi.z <= RL(0.0)) return vec3(RL(0.0), RL(0.0), RL(0.0));
    real a = m.exponent;
    real spec = phong_is_delta(m) ? RL(0.0)
                                  : (a + RL(2.0)) * (RL(0.5) * TIDE_INV_PI) * phong_lobe(a, wo, wi);
    return v_scale(v_add(v_scale(m.kd, TIDE_INV_PI), v_scale(m.ks, spec)), wi.z);
}

TIDE_FN real phong_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= RL(0.0) || wi.z <= RL(0.0)) return RL(0.0);
    real a = m.exponent, ps = phong_spec_prob(m);
    real spec = phong_is_delta(m)
                    ? RL(0.0)
                    : TIDE_PHONG_PDF_NORM(a) * (RL(0.5) * TIDE_INV_PI) * phong_lobe(a, wo, wi);
    return ps * spec + (RL(1.0) - ps) * wi.z * TIDE_INV_PI;
}

TIDE_FN BrdfSample phong_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    BrdfSample s = brdf_sample_none();
    if (wo.z <= RL(0.0)) return s;
    real ps = phong_spec_prob(m);
    Vec3 r = reflect_z(wo);
    if (u3 < ps && phong_is_delta(m)) {
        s.wi = r;
        s.weight = v_scale(m.ks, RL(1.0) / ps);
        s.pdf = ps;
        s.lobe = TIDE_LOBE_REFLECT | TIDE_LOBE_DELTA;
        return s;
    }
    if (u3 < ps) {
        // cos(alpha) = u^(1 / (a + 1)), in log form for huge exponents.
        real y = fast_log(RL(1.0) - u1) / (m.exponent + RL(1.0));
        s.wi = direction_around(r, one_minus_exp(RL(2.0) * y), fast_exp(y), RL(2.0) * TIDE_PI * u2);
    } else {
        s.wi = sample_cosine_hemisphere(u1, u2);
    }
    return reflection_sample(s.wi, phong_eval(m, wo, s.wi), phong_pdf(m, wo, s.wi));
}
#endif
