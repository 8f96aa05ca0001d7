// Rough dielectric (Mitsuba 3's roughdielectric): microfacet reflection and refraction with
// the GGX or Beckmann distribution of brdf_microfacet.h, anisotropic (ax, ay), Mitsuba's
// separable masking G = G1(wo) G1(wi), and the exact dielectric Fresnel term at the microfacet
// normal h (docs/brdfs.md, "Rough dielectric").
// Transmissive: the normal keeps its winding and wo.z < 0 means inside; ior is inside over
// outside, eta the index of the far side over wo's side (ior, or 1 / ior from inside).
//   reflection  (wo.z wi.z > 0): h = normalize(wo + wi),
//               f cos = ks F D G / (4 |cos_o|)
//   refraction  (wo.z wi.z < 0): h = normalize(wo + eta wi),
//               f cos = kd (1 - F) D G |wo.h| |wi.h| / (|cos_o| (wo.h + eta wi.h)^2)
// with h turned to the macro normal's side and both directions on the side of h that their
// macro cosine claims (else 0: a facet is not seen from behind). The refraction term carries
// radiance's 1 / eta^2 (Mitsuba's radiance mode), which cancels the eta^2 of the
// refraction's half-vector Jacobian. Sampling: a visible normal h for wo (turned above the
// surface), then reflection with probability F(wo.h), else refraction; the pdf is
// D_wo(h) F / (4 |wo.h|), or D_wo(h) (1 - F) eta^2 |wi.h| / (wo.h + eta wi.h)^2. ks and kd
// are Mitsuba's specular_reflectance and specular_transmittance.
#ifndef TIDE_SHARED_BRDF_ROUGH_DIELECTRIC_H
#define TIDE_SHARED_BRDF_ROUGH_DIELECTRIC_H
#include "brdf_common.h"
#include "brdf_microfacet.h"

// The microfacet normal of a pair (wo, wi) and what the pair means: h above the macro surface,
// eta (far side over wo's side; 1 for reflection), and whether the configuration is possible
// (wo.z != 0, wi.z != 0, each direction on the side of h its cosine claims).
typedef struct {
    Vec3 h;
    real eta, vh, lh;  // vh = wo.h, lh = wi.h
    int reflect, valid;
} RoughDielectricPair;

TIDE_FN RoughDielectricPair rough_dielectric_pair(BrdfParams m, Vec3 wo, Vec3 wi) {
    RoughDielectricPair p;
    p.reflect = wo.z * wi.z > RL(0.0);
    real eta = wo.z > RL(0.0) ? m.ior : RL(1.0) / m.ior;
    p.eta = p.reflect ? RL(1.0) : eta;
    Vec3 h = v_add(wo, v_scale(wi, p.eta));
    real len2 = v_length2(h);
    h = v_scale(h, (h.z < RL(0.0) ? -RL(1.0) : RL(1.0)) * fast_rsqrt(fmax(len2, RL(1e-30))));
    p.h = h;
    p.vh = v_dot(wo, h);
    p.lh = v_dot(wi, h);
    p.valid = wo.z != RL(0.0) && wi.z != RL(0.0) && len2 > RL(0.0) && h.z > RL(0.0) &&
              p.vh * wo.z > RL(0.0) && p.lh * wi.z > RL(0.0);
    return p;
}

TIDE_FN Vec3 rough_dielectric_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    RoughDielectricPair p = rough_dielectric_pair(m, wo, wi);
    if (!p.valid) return vec3(RL(0.0), RL(0.0), RL(0.0));
    Microfacet d = microfacet_of(m);
    real f = fresnel_dielectric(p.vh, m.ior);
    real dg = mf_d(d, p.h) * mf_g1(d, wo) * mf_g1(d, wi) / fabs(wo.z);
    if (p.reflect) return v_scale(m.ks, f * dg * RL(0.25));
    real den = p.vh + p.eta * p.lh;
    return v_scale(m.kd, (RL(1.0) - f) * dg * fabs(p.vh * p.lh) / (den * den));
}

TIDE_FN real rough_dielectric_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    RoughDielectricPair p = rough_dielectric_pair(m, wo, wi);
    if (!p.valid) return RL(0.0);
    Microfacet d = microfacet_of(m);
    real f = fresnel_dielectric(p.vh, m.ior);
    // The visible-normal density of h for wo turned above the surface (brdf_microfacet.h).
    real pdf_h = mf_g1(d, wo) * fabs(p.vh) * mf_d(d, p.h) / fabs(wo.z);
    if (p.reflect) return pdf_h * f / (RL(4.0) * fabs(p.vh));
    real den = p.vh + p.eta * p.lh;
    return pdf_h * (RL(1.0) - f) * p.eta * p.eta * fabs(p.lh) / (den * den);
}

// The refraction of wo through a facet of normal h (either orientation) from wo's side of the
// macro surface: the tangential part scaled by 1 / eta, eta (set) the far side's index over
// wo's side's; *sin2_t >= 1 is total internal reflection.
TIDE_FN Vec3 refract_about(Vec3 wo, Vec3 h, real ior, real* eta, real* sin2_t) {
    real c = v_dot(wo, h);
    real e = wo.z > RL(0.0) ? ior : RL(1.0) / ior;
    real ac = fabs(c), s2 = (RL(1.0) - ac * ac) / (e * e);
    real cos_t = safe_sqrt(RL(1.0) - s2);
    Vec3 hv = v_scale(h, c < RL(0.0) ? -RL(1.0) : RL(1.0));  // h turned to wo's side
    *eta = e;
    *sin2_t = s2;
    return v_add(v_scale(wo, -RL(1.0) / e), v_scale(hv, ac / e - cos_t));
}

// u1, u2 draw the visible normal, u3 picks reflection (u3 < F) or refraction.
TIDE_FN BrdfSample rough_dielectric_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    BrdfSample s = brdf_sample_none();
    if (wo.z == RL(0.0)) return s;
    real side = wo.z > RL(0.0) ? RL(1.0) : -RL(1.0);
    Vec3 h = mf_sample_h(microfacet_of(m), v_scale(wo, side), u1, u2);
    real f = fresnel_dielectric(v_dot(wo, h), m.ior);
    int reflect = u3 < f;
    real eta, sin2_t;
    Vec3 wt = refract_about(wo, h, m.ior, &eta, &sin2_t);
    Vec3 wi = v_select(reflect, reflect_about(wo, h), wt);
    // The sampled lobe must leave on its side of the macro surface (else the pair means the
    // other lobe, whose density this sample does not follow: a failed sample, as Mitsuba's G1
    // makes it).
    int ok = reflect ? wi.z * wo.z > RL(0.0) : wi.z * wo.z < RL(0.0) && sin2_t < RL(1.0);
    return lobe_sample(ok, wi, rough_dielectric_eval(m, wo, wi), rough_dielectric_pdf(m, wo, wi),
                       !reflect, eta);
}
#endif
