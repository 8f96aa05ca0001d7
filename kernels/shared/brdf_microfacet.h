// Microfacet reflection, f cos = F D G / (4 cos_o):
//  - Blinn-Phong microfacet (the lecture): D = (a + 2) / (2 pi) cos^a(theta_h), Cook-Torrance
//    G, Fresnel per RGB channel (Schlick with F0 = ks, or exact for a conductor); half vectors
//    sampled with density D cos(theta_h).
//  - Rough conductor: GGX (Trowbridge-Reitz) or Beckmann D, anisotropic (ax, ay), Smith G
//    (height-correlated), both sampling visible normals: GGX by Heitz 2018 ("Sampling the GGX
//    Distribution of Visible Normals"), Beckmann by Heitz and d'Eon 2014 with Jakob's
//    inversion of the visible-slope CDF (the method of pbrt-v3 and Mitsuba).
#ifndef TIDE_SHARED_BRDF_MICROFACET_H
#define TIDE_SHARED_BRDF_MICROFACET_H
#include "brdf_common.h"
#include "sampling.h"
#include "special.h"

// Reflect wo about the half vector h.
TIDE_FN Vec3 reflect_about(Vec3 wo, Vec3 h) {
    return v_sub(v_scale(h, 2.0f * v_dot(wo, h)), wo);
}

// ---- Blinn-Phong distribution with Cook-Torrance masking -------------------------------------
TIDE_FN float blinn_d(Vec3 h, float a) {
    return h.z > 0.0f ? (a + 2.0f) * (0.5f * TIDE_INV_PI) * pow_cos(h.x * h.x + h.y * h.y, a)
                      : 0.0f;
}

TIDE_FN Vec3 blinn_phong_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return vec3(0.0f, 0.0f, 0.0f);
    Vec3 h = v_normalize(v_add(wo, wi));
    float nh = h.z, vh = fmax(v_dot(wo, h), 1e-7f), nv = wo.z, nl = wi.z;
    // G / (4 nv) written so that it stays finite as nv and nl go to 0 (BRDF_NOTES.md).
    float g4 = fmin(0.25f / nv, fmin(nh / (2.0f * vh), nh * nl / (2.0f * nv * vh)));
    return v_scale(fresnel_metal(m, vh), blinn_d(h, m.exponent) * g4);
}

TIDE_FN float blinn_phong_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    Vec3 h = v_normalize(v_add(wo, wi));
    float vh = v_dot(wo, h);
    return vh > 0.0f ? blinn_d(h, m.exponent) * h.z / (4.0f * vh) : 0.0f;
}

TIDE_FN BrdfSample blinn_phong_sample(BrdfParams m, Vec3 wo, float u1, float u2) {
    BrdfSample s = brdf_sample_none();
    if (wo.z <= 0.0f) return s;
    // cos(theta_h) = u^(1 / (a + 2)), in log form for huge exponents.
    float y = fast_log(1.0f - u1) / (m.exponent + 2.0f);
    Vec3 h = direction_around(vec3(0.0f, 0.0f, 1.0f), one_minus_exp(2.0f * y), fast_exp(y),
                              2.0f * TIDE_PI * u2);
    s.wi = reflect_about(wo, h);
    return reflection_sample(s.wi, blinn_phong_eval(m, wo, s.wi), blinn_phong_pdf(m, wo, s.wi));
}

// ---- GGX and Beckmann with Smith masking -----------------------------------------------------
typedef struct {
    float ax, ay;
    int beckmann;
} Microfacet;

TIDE_FN Microfacet microfacet_of(BrdfParams m) {
    Microfacet d;
    d.ax = fmax(m.ax, 1e-4f);
    d.ay = fmax(m.ay, 1e-4f);
#if defined(__OPENCL_C_VERSION__) && !defined(TIDE_BECKMANN)
    d.beckmann = 0;  // no Beckmann material: its sampling loop stays out of the kernel
#else
    d.beckmann = (m.flags & TIDE_BRDF_F_BECKMANN) != 0u;
#endif
    return d;
}

TIDE_FN float mf_d(Microfacet d, Vec3 h) {
    if (h.z <= 0.0f) return 0.0f;
    float x = h.x / d.ax, y = h.y / d.ay, z2 = h.z * h.z;
    float e = x * x + y * y;
    if (d.beckmann) return fast_exp(-e / z2) / (TIDE_PI * d.ax * d.ay * z2 * z2);
    float q = e + z2;
    return 1.0f / (TIDE_PI * d.ax * d.ay * q * q);
}

// Smith Lambda(w), exact for both (the visible-normal pdfs below need the exact G1):
// GGX (sqrt(1 + alpha^2 tan^2) - 1) / 2; Beckmann (erf(a) - 1) / 2 + exp(-a^2) / (2 a sqrt(pi)),
// a = 1 / (alpha tan(theta)).
TIDE_FN float mf_lambda(Microfacet d, Vec3 w) {
    float t2 = (d.ax * d.ax * w.x * w.x + d.ay * d.ay * w.y * w.y) / fmax(w.z * w.z, 1e-20f);
    if (!d.beckmann) return 0.5f * (fast_sqrt(1.0f + t2) - 1.0f);
    float a = fast_rsqrt(fmax(t2, 1e-20f));
    if (a > 8.0f) return 0.0f;  // erfc(8) ~ 1e-29
    return 0.5f * (erf(a) - 1.0f) + fast_exp(-a * a) / (2.0f * a * 1.77245385f);
}
TIDE_FN float mf_g1(Microfacet d, Vec3 w) {
    return 1.0f / (1.0f + mf_lambda(d, w));
}
TIDE_FN float mf_g2(Microfacet d, Vec3 wo, Vec3 wi) {
    return 1.0f / (1.0f + mf_lambda(d, wo) + mf_lambda(d, wi));
}

// Density of sampled half vectors: the visible normals, G1(wo) max(0, wo.h) D(h) / cos_o.
TIDE_FN float mf_pdf_h(Microfacet d, Vec3 wo, Vec3 h) {
    return mf_g1(d, wo) * fmax(v_dot(wo, h), 0.0f) * mf_d(d, h) / wo.z;
}

// Solid-angle density of wi = reflect(wo, h) for visible-normal sampled h: pdf_h / (4 wo.h).
TIDE_FN float mf_reflection_pdf(Microfacet d, Vec3 wo, Vec3 wi) {
    Vec3 h = v_normalize(v_add(wo, wi));
    float vh = v_dot(wo, h);
    return vh > 0.0f ? mf_pdf_h(d, wo, h) / (4.0f * vh) : 0.0f;
}

// Visible slopes of the unit-roughness Beckmann distribution for a direction at cos_t to the
// normal, in the plane of incidence (x) and across it (y): Jakob's inversion of the CDF.
TIDE_FN Vec3 beckmann_visible_slopes(float cos_t, float u1, float u2) {
    if (cos_t > 0.9999f) {  // normal incidence: the slope distribution itself
        float r = sqrt(-log(fmax(1.0f - u1, 1e-30f))), phi = 2.0f * TIDE_PI * u2;
        return vec3(r * cos(phi), r * sin(phi), 0.0f);
    }
    float sin_t = sqrt(fmax(0.0f, 1.0f - cos_t * cos_t));
    float tan_t = sin_t / cos_t, cot_t = 1.0f / tan_t;
    float a = -1.0f, c = erf(cot_t);
    float sx = fmax(u1, 1e-6f);
    float theta = acos(cos_t);
    float fit = 1.0f + theta * (-0.876f + theta * (0.4265f - 0.0594f * theta));
    float b = c - (1.0f + c) * pow(1.0f - sx, fit);
    const float inv_sqrt_pi = 0.56418958f;
    float norm = 1.0f / (1.0f + c + inv_sqrt_pi * tan_t * exp(-cot_t * cot_t));
    for (int it = 0; it < 10; ++it) {
        if (!(b >= a && b <= c)) b = 0.5f * (a + c);
        float ie = erf_inv(b);
        float value = norm * (1.0f + b + inv_sqrt_pi * tan_t * exp(-ie * ie)) - sx;
        float deriv = norm * (1.0f - ie * tan_t);
        if (fabs(value) < 1e-5f) break;
        if (value > 0.0f)
            c = b;
        else
            a = b;
        b -= value / deriv;
    }
    return vec3(erf_inv(b), erf_inv(2.0f * fmax(u2, 1e-6f) - 1.0f), 0.0f);
}

// Beckmann visible normal: stretch wo to unit roughness, sample the visible slopes, rotate
// them to wo's azimuth, unstretch.
TIDE_FN Vec3 beckmann_sample_visible(Microfacet d, Vec3 wo, float u1, float u2) {
    Vec3 w = v_normalize(vec3(d.ax * wo.x, d.ay * wo.y, wo.z));
    Vec3 s = beckmann_visible_slopes(w.z, u1, u2);
    float r = sqrt(w.x * w.x + w.y * w.y);
    float cp = r > 0.0f ? w.x / r : 1.0f, sp = r > 0.0f ? w.y / r : 0.0f;
    float x = (cp * s.x - sp * s.y) * d.ax, y = (sp * s.x + cp * s.y) * d.ay;
    return v_normalize(vec3(-x, -y, 1.0f));
}

TIDE_FN Vec3 mf_sample_h(Microfacet d, Vec3 wo, float u1, float u2) {
    if (d.beckmann) return beckmann_sample_visible(d, wo, u1, u2);
    float phi = 2.0f * TIDE_PI * u2;
    // Heitz 2018: stretch to the hemisphere configuration, sample the projected disk, unstretch.
    Vec3 vh = v_normalize(vec3(d.ax * wo.x, d.ay * wo.y, wo.z));
    float lensq = vh.x * vh.x + vh.y * vh.y;
    Vec3 t1 = v_select(lensq > 0.0f, v_scale(vec3(-vh.y, vh.x, 0.0f), fast_rsqrt(lensq)),
                       vec3(1.0f, 0.0f, 0.0f));
    Vec3 t2 = v_cross(vh, t1);
    float r = fast_sqrt(u1);
    float p1 = r * fast_cos(phi), p2 = r * fast_sin(phi);
    float s = 0.5f * (1.0f + vh.z);
    p2 = (1.0f - s) * safe_sqrt(1.0f - p1 * p1) + s * p2;
    Vec3 nh = v_add(v_add(v_scale(t1, p1), v_scale(t2, p2)),
                    v_scale(vh, safe_sqrt(1.0f - p1 * p1 - p2 * p2)));
    return v_normalize(vec3(d.ax * nh.x, d.ay * nh.y, fmax(nh.z, 1e-7f)));
}

// Rough conductor (f cos = F D G2 / (4 cos_o)) with the metal Fresnel term.
TIDE_FN Vec3 rough_conductor_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return vec3(0.0f, 0.0f, 0.0f);
    Microfacet d = microfacet_of(m);
    Vec3 h = v_normalize(v_add(wo, wi));
    float k = mf_d(d, h) * mf_g2(d, wo, wi) / (4.0f * wo.z);
    return v_scale(fresnel_metal(m, v_dot(wo, h)), k);
}
TIDE_FN float rough_conductor_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    return mf_reflection_pdf(microfacet_of(m), wo, wi);
}
TIDE_FN BrdfSample rough_conductor_sample(BrdfParams m, Vec3 wo, float u1, float u2) {
    BrdfSample s = brdf_sample_none();
    if (wo.z <= 0.0f) return s;
    s.wi = reflect_about(wo, mf_sample_h(microfacet_of(m), wo, u1, u2));
    return reflection_sample(s.wi, rough_conductor_eval(m, wo, s.wi),
                             rough_conductor_pdf(m, wo, s.wi));
}
#endif
