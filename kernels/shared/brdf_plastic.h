// Layered plastic: a diffuse base kd under a dielectric coat of index ior, as Mitsuba 3's
// plastic and roughplastic (docs/brdfs.md, "Plastic" and "Rough plastic"):
//   smooth coat: a delta reflection with the exact Fresnel F(cos_o), plus
//   rough coat:  a GGX or Beckmann microfacet reflection with the dielectric Fresnel
//                (ax, ay roughness) and Mitsuba's separable masking G1(wo) G1(wi);
//   base, both:  kd' / pi T(cos_i) T(cos_o) / ior^2, light entering and leaving the coat,
//                with the light reflected back inside the coat summed up: kd' = kd / (1 - R),
//                or kd / (1 - kd R) with TIDE_BRDF_F_NONLINEAR, R the coat's diffuse
//                reflectance from inside. Smooth coat: T = 1 - F and R = Fdr_int from
//                Mitsuba's fits; rough coat: T and R from its table (m.coat).
// The base term is reciprocal. One layer is sampled, the coat with probability
// F(cos_o) / (F(cos_o) + (1 - F(cos_o)) lum(kd)); pdfs are mixed.
#ifndef TIDE_SHARED_BRDF_PLASTIC_H
#define TIDE_SHARED_BRDF_PLASTIC_H
#include "brdf_common.h"
#include "brdf_microfacet.h"
#include "sampling.h"

TIDE_FN real plastic_coat_prob(BrdfParams m, real cos_o) {
    real f = fresnel_dielectric(cos_o, m.ior);
    real b = (RL(1.0) - f) * luminance(m.kd);
    return f + b > RL(0.0) ? f / (f + b) : RL(1.0);
}

// The hemispherical average of the dielectric Fresnel reflectance for relative index eta,
// by Mitsuba's fits (Egan and Hilgeman below 1, d'Eon and Irving above; within 0.6% of the
// integral for eta from 1/2 to 2: tests/brdf_test.cpp, PlasticFit; docs/brdfs.md).
TIDE_FN real fresnel_diffuse_reflectance(real eta) {
    real ie = RL(1.0) / eta;
    real below = RL(0.0636) * ie + eta * (eta * RL(-1.4399) + RL(0.7099)) + RL(0.6681);
    real above =
        RL(0.919317) +
        ie * (RL(-3.4793) +
              ie * (RL(6.75335) + ie * (RL(-7.80989) + ie * (RL(4.98554) - RL(1.36881) * ie))));
    return eta < RL(1.0) ? below : above;
}

// The rough coat's transmittance at cosine mu, as Mitsuba looks it up: linear between nodes.
TIDE_FN real coat_transmittance(BrdfParams m, real mu) {
    real x = mu * (real)(TIDE_COAT_RES - 1u);
    uint i = (uint)x;
    i = i < TIDE_COAT_RES - 2u ? i : TIDE_COAT_RES - 2u;
    real v0 = (real)m.coat[i], v1 = (real)m.coat[i + 1u];
    return v0 + (x - (real)i) * (v1 - v0);
}

TIDE_FN Vec3 plastic_base_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    int rough = m.type == TIDE_BRDF_ROUGH_PLASTIC;
    real t = rough ? coat_transmittance(m, wi.z) * coat_transmittance(m, wo.z)
                   : (RL(1.0) - fresnel_dielectric(wi.z, m.ior)) *
                         (RL(1.0) - fresnel_dielectric(wo.z, m.ior));
    real fdr = rough ? (real)m.coat[TIDE_COAT_RES] : fresnel_diffuse_reflectance(RL(1.0) / m.ior);
    real nl = (m.flags & TIDE_BRDF_F_NONLINEAR) ? RL(1.0) : RL(0.0);
    // Each channel chained to the previous one (+ 0 x it): three independent copies would be
    // packed into <3 x float> by LLVM's SLP pass, which stops PoCL's vectorizer (docs/pocl.md).
    real kx = m.kd.x / (RL(1.0) - fdr * (nl * m.kd.x + RL(1.0) - nl));
    real ky = m.kd.y / (RL(1.0) - fdr * (nl * m.kd.y + RL(1.0) - nl) + RL(0.0) * kx);
    real kz = m.kd.z / (RL(1.0) - fdr * (nl * m.kd.z + RL(1.0) - nl) + RL(0.0) * ky);
    Vec3 kd = vec3(kx, ky, kz);
    return v_scale(kd, t * TIDE_INV_PI * wi.z / (m.ior * m.ior));
}

TIDE_FN Vec3 rough_coat_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    Microfacet d = microfacet_of(m);
    Vec3 h = v_normalize(v_add(wo, wi));
    real f = fresnel_dielectric(v_dot(wo, h), m.ior);
    real k = f * mf_d(d, h) * mf_g1(d, wo) * mf_g1(d, wi) / (RL(4.0) * wo.z);
    return vec3(k, k, k);
}

TIDE_FN Vec3 plastic_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= RL(0.0) || wi.z <= RL(0.0)) return vec3(RL(0.0), RL(0.0), RL(0.0));
    Vec3 base = plastic_base_eval(m, wo, wi);
    return m.type == TIDE_BRDF_ROUGH_PLASTIC ? v_add(base, rough_coat_eval(m, wo, wi)) : base;
}

TIDE_FN real plastic_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= RL(0.0) || wi.z <= RL(0.0)) return RL(0.0);
    real pc = plastic_coat_prob(m, wo.z);
    real coat = m.type == TIDE_BRDF_ROUGH_PLASTIC ? pc * mf_reflection_pdf(microfacet_of(m), wo, wi)
                                                  : RL(0.0);
    return coat + (RL(1.0) - pc) * wi.z * TIDE_INV_PI;
}

TIDE_FN BrdfSample plastic_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    BrdfSample s = brdf_sample_none();
    if (wo.z <= RL(0.0)) return s;
    real pc = plastic_coat_prob(m, wo.z);
    int rough = m.type == TIDE_BRDF_ROUGH_PLASTIC;
    if (u3 < pc && !rough) {
        real f = fresnel_dielectric(wo.z, m.ior);
        s.wi = reflect_z(wo);
        s.weight = vec3(f / pc, f / pc, f / pc);
        s.pdf = pc;
        s.lobe = TIDE_LOBE_REFLECT | TIDE_LOBE_DELTA;
        return s;
    }
    if (u3 < pc) {
        s.wi = reflect_about(wo, mf_sample_h(microfacet_of(m), wo, u1, u2));
    } else {
        s.wi = sample_cosine_hemisphere(u1, u2);
    }
    return reflection_sample(s.wi, plastic_eval(m, wo, s.wi), plastic_pdf(m, wo, s.wi));
}

// Rough plastic is plastic's code with the GGX coat (it reads m.type).
TIDE_FN Vec3 rough_plastic_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    return plastic_eval(m, wo, wi);
}
TIDE_FN real rough_plastic_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    return plastic_pdf(m, wo, wi);
}
TIDE_FN BrdfSample rough_plastic_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    return plastic_sample(m, wo, u1, u2, u3);
}
#endif
