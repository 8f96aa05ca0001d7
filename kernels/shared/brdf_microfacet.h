// Microfacet reflection, f cos = F D G / (4 cos_o):
//  - Blinn-Phong microfacet (the lecture: Bikker, "BRDFs", docs/brdfs.md):
//    D = (a + 2) / (2 pi) cos^a(theta_h), Cook-Torrance G, Fresnel per RGB channel (Schlick
//    with F0 = ks, or exact for a conductor); half vectors sampled with density D cos(theta_h).
//  - Rough conductor: GGX (Trowbridge-Reitz) or Beckmann D, anisotropic (ax, ay), Smith G
//    (height-correlated), both sampling visible normals: GGX by Heitz 2018 ("Sampling the GGX
//    Distribution of Visible Normals"), Beckmann by Heitz and d'Eon 2014 with Jakob's
//    inversion of the visible-slope CDF (the method of pbrt-v3 and Mitsuba).
#ifndef TIDE_SHARED_BRDF_MICROFACET_H
#define TIDE_SHARED_BRDF_MICROFACET_H
#include "brdf_common.h"
#include "sampling.h"
#include "special.h"

// 1 / sqrt(pi). The float build keeps its 8-digit constant (bit for bit the same image); that
// rounds to a float one ULP from the nearest, so the double build writes the full value.
#ifdef TIDE_DOUBLE
#define TIDE_INV_SQRT_PI 0.56418958354775628695
#else
#define TIDE_INV_SQRT_PI 0.56418958f
#endif

// Reflect wo about the half vector h.
TIDE_FN Vec3 reflect_about(Vec3 wo, Vec3 h) {
    return v_sub(v_scale(h, RL(2.0) * v_dot(wo, h)), wo);
}

// ---- Blinn-Phong distribution with Cook-Torrance masking -------------------------------------
TIDE_FN real blinn_d(Vec3 h, real a) {
    return h.z > RL(0.0)
               ? (a + RL(2.0)) * (RL(0.5) * TIDE_INV_PI) * pow_cos(h.x * h.x + h.y * h.y, a)
               : RL(0.0);
}

TIDE_FN Vec3 blinn_phong_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= RL(0.0) || wi.z <= RL(0.0)) return vec3(RL(0.0), RL(0.0), RL(0.0));
    Vec3 h = v_normalize(v_add(wo, wi));
    real nh = h.z, vh = fmax(v_dot(wo, h), RL(1e-7)), nv = wo.z, nl = wi.z;
    // G / (4 nv) written so that it stays finite as nv and nl go to 0 (docs/brdfs.md,
    // Blinn-Phong microfacet).
    real g4 = fmin(RL(0.25) / nv, fmin(nh / (RL(2.0) * vh), nh * nl / (RL(2.0) * nv * vh)));
    return v_scale(fresnel_metal(m, vh), blinn_d(h, m.exponent) * g4);
}

TIDE_FN real blinn_phong_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= RL(0.0) || wi.z <= RL(0.0)) return RL(0.0);
    Vec3 h = v_normalize(v_add(wo, wi));
    real vh = v_dot(wo, h);
    return vh > RL(0.0) ? blinn_d(h, m.exponent) * h.z / (RL(4.0) * vh) : RL(0.0);
}

TIDE_FN BrdfSample blinn_phong_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    (void)u3;
    BrdfSample s = brdf_sample_none();
    if (wo.z <= RL(0.0)) return s;
    // cos(theta_h) = u^(1 / (a + 2)), in log form for huge exponents.
    real y = fast_log(RL(1.0) - u1) / (m.exponent + RL(2.0));
    Vec3 h = direction_around(vec3(RL(0.0), RL(0.0), RL(1.0)), one_minus_exp(RL(2.0) * y),
                              fast_exp(y), RL(2.0) * TIDE_PI * u2);
    s.wi = reflect_about(wo, h);
    return reflection_sample(s.wi, blinn_phong_eval(m, wo, s.wi), blinn_phong_pdf(m, wo, s.wi));
}

// ---- GGX and Beckmann with Smith masking -----------------------------------------------------
typedef struct {
    real ax, ay;
    int beckmann;
} Microfacet;

TIDE_FN Microfacet microfacet_of(BrdfParams m) {
    Microfacet d;
    d.ax = fmax(m.ax, RL(1e-4));
    d.ay = fmax(m.ay, RL(1e-4));
#if defined(__OPENCL_C_VERSION__) && !defined(TIDE_BECKMANN)
    d.beckmann = 0;  // no Beckmann material: its sampling loop stays out of the kernel
#else
    d.beckmann = (m.flags & TIDE_BRDF_F_BECKMANN) != 0u;
#endif
    return d;
}

TIDE_FN real mf_d(Microfacet d, Vec3 h) {
    if (h.z <= RL(0.0)) return RL(0.0);
    real x = h.x / d.ax, y = h.y / d.ay, z2 = h.z * h.z;
    real e = x * x + y * y;
    if (d.beckmann) return fast_exp(-e / z2) / (TIDE_PI * d.ax * d.ay * z2 * z2);
    real q = e + z2;
    return RL(1.0) / (TIDE_PI * d.ax * d.ay * q * q);
}

// Smith Lambda(w), exact for both (the visible-normal pdfs below need the exact G1):
// GGX (sqrt(1 + alpha^2 tan^2) - 1) / 2; Beckmann (erf(a) - 1) / 2 + exp(-a^2) / (2 a sqrt(pi)),
// a = 1 / (alpha tan(theta)).
TIDE_FN real mf_lambda(Microfacet d, Vec3 w) {
    real t2 = (d.ax * d.ax * w.x * w.x + d.ay * d.ay * w.y * w.y) / fmax(w.z * w.z, RL(1e-20));
    if (!d.beckmann) return RL(0.5) * (fast_sqrt(RL(1.0) + t2) - RL(1.0));
    real a = fast_rsqrt(fmax(t2, RL(1e-20)));
    if (a > RL(8.0)) return RL(0.0);  // erfc(8) ~ 1e-29
    return RL(0.5) * (erf(a) - RL(1.0)) +
           fast_exp(-a * a) / (RL(2.0) * a * RL(1.7724538509055160273));
}
TIDE_FN real mf_g1(Microfacet d, Vec3 w) {
    return RL(1.0) / (RL(1.0) + mf_lambda(d, w));
}
// Smith's G2 in the separable form G1(wo) G1(wi), Mitsuba's (docs/brdfs.md, "Rough conductor").
// wi chained through G1(wo) (v_chain): otherwise LLVM's SLP pass packs the two G1 into
// <2 x float>, which kept shade_rough_conductor scalar on some hosts (docs/pocl.md).
TIDE_FN real mf_g2(Microfacet d, Vec3 wo, Vec3 wi) {
    real g_o = mf_g1(d, wo);
    return g_o * mf_g1(d, v_chain(wi, g_o));
}

// Density of sampled half vectors: the visible normals, G1(wo) max(0, wo.h) D(h) / cos_o.
TIDE_FN real mf_pdf_h(Microfacet d, Vec3 wo, Vec3 h) {
    return mf_g1(d, wo) * fmax(v_dot(wo, h), RL(0.0)) * mf_d(d, h) / wo.z;
}

// Solid-angle density of wi = reflect(wo, h) for visible-normal sampled h: pdf_h / (4 wo.h).
TIDE_FN real mf_reflection_pdf(Microfacet d, Vec3 wo, Vec3 wi) {
    Vec3 h = v_normalize(v_add(wo, wi));
    real vh = v_dot(wo, h);
    return vh > RL(0.0) ? mf_pdf_h(d, wo, h) / (RL(4.0) * vh) : RL(0.0);
}

// Visible slopes of the unit-roughness Beckmann distribution for a direction at cos_t to the
// normal, in the plane of incidence (x) and across it (y): Jakob's inversion of the CDF.
TIDE_FN Vec3 beckmann_visible_slopes(real cos_t, real u1, real u2) {
    // Normal incidence (within 5e-4 rad): the slope distribution itself. The general form below
    // holds down to there; above it the visible slopes are skewed by tan(theta) x slope, which a
    // threshold of 1 - 1e-4 ignored: alpha 0.01 at 45 degrees (0.6 degrees once stretched)
    // failed the chi-square test by that 1% skew (docs/brdfs.md, "Rough dielectric").
    if (cos_t > RL(0.9999999)) {
        real r = sqrt(-log(fmax(RL(1.0) - u1, RL(1e-30)))), phi = RL(2.0) * TIDE_PI * u2;
        return vec3(r * cos(phi), r * sin(phi), RL(0.0));
    }
    real sin_t = sqrt(fmax(RL(0.0), RL(1.0) - cos_t * cos_t));
    real tan_t = sin_t / cos_t, cot_t = RL(1.0) / tan_t;
    real a = -RL(1.0), c = erf(cot_t);
    real sx = fmax(u1, RL(1e-6));
    real theta = acos(cos_t);
    real fit = RL(1.0) + theta * (-RL(0.876) + theta * (RL(0.4265) - RL(0.0594) * theta));
    real b = c - (RL(1.0) + c) * pow(RL(1.0) - sx, fit);
    const real inv_sqrt_pi = TIDE_INV_SQRT_PI;
    real norm = RL(1.0) / (RL(1.0) + c + inv_sqrt_pi * tan_t * exp(-cot_t * cot_t));
    for (int it = 0; it < 10; ++it) {
        if (!(b >= a && b <= c)) b = RL(0.5) * (a + c);
        real ie = erf_inv(b);
        real value = norm * (RL(1.0) + b + inv_sqrt_pi * tan_t * exp(-ie * ie)) - sx;
        real deriv = norm * (RL(1.0) - ie * tan_t);
        if (fabs(value) < RL(1e-5)) break;
        if (value > RL(0.0))
            c = b;
        else
            a = b;
        b -= value / deriv;
    }
    return vec3(erf_inv(b), erf_inv(RL(2.0) * fmax(u2, RL(1e-6)) - RL(1.0)), RL(0.0));
}

// Beckmann visible normal: stretch wo to unit roughness, sample the visible slopes, rotate
// them to wo's azimuth, unstretch.
TIDE_FN Vec3 beckmann_sample_visible(Microfacet d, Vec3 wo, real u1, real u2) {
    Vec3 w = v_normalize(vec3(d.ax * wo.x, d.ay * wo.y, wo.z));
    Vec3 s = beckmann_visible_slopes(w.z, u1, u2);
    real r = sqrt(w.x * w.x + w.y * w.y);
    real cp = r > RL(0.0) ? w.x / r : RL(1.0), sp = r > RL(0.0) ? w.y / r : RL(0.0);
    real x = (cp * s.x - sp * s.y) * d.ax, y = (sp * s.x + cp * s.y) * d.ay;
    return v_normalize(vec3(-x, -y, RL(1.0)));
}

TIDE_FN Vec3 mf_sample_h(Microfacet d, Vec3 wo, real u1, real u2) {
    if (d.beckmann) return beckmann_sample_visible(d, wo, u1, u2);
    real phi = RL(2.0) * TIDE_PI * u2;
    // Heitz 2018: stretch to the hemisphere configuration, sample the projected disk, unstretch.
    Vec3 vh = v_normalize(vec3(d.ax * wo.x, d.ay * wo.y, wo.z));
    real lensq = vh.x * vh.x + vh.y * vh.y;
    Vec3 t1 = v_select(lensq > RL(0.0), v_scale(vec3(-vh.y, vh.x, RL(0.0)), fast_rsqrt(lensq)),
                       vec3(RL(1.0), RL(0.0), RL(0.0)));
    Vec3 t2 = v_cross(vh, t1);
    real r = fast_sqrt(u1);
    real p1 = r * fast_cos(phi), p2 = r * fast_sin(phi);
    real s = RL(0.5) * (RL(1.0) + vh.z);
    p2 = (RL(1.0) - s) * safe_sqrt(RL(1.0) - p1 * p1) + s * p2;
    Vec3 nh = v_add(v_add(v_scale(t1, p1), v_scale(t2, p2)),
                    v_scale(vh, safe_sqrt(RL(1.0) - p1 * p1 - p2 * p2)));
    return v_normalize(vec3(d.ax * nh.x, d.ay * nh.y, fmax(nh.z, RL(1e-7))));
}

// Rough conductor (f cos = F D G2 / (4 cos_o)) with the metal Fresnel term.
TIDE_FN Vec3 rough_conductor_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= RL(0.0) || wi.z <= RL(0.0)) return vec3(RL(0.0), RL(0.0), RL(0.0));
    Microfacet d = microfacet_of(m);
    Vec3 h = v_normalize(v_add(wo, wi));
    real k = mf_d(d, h) * mf_g2(d, wo, wi) / (RL(4.0) * wo.z);
    return v_scale(fresnel_metal(m, v_dot(wo, h)), k);
}
TIDE_FN real rough_conductor_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= RL(0.0) || wi.z <= RL(0.0)) return RL(0.0);
    return mf_reflection_pdf(microfacet_of(m), wo, wi);
}
TIDE_FN BrdfSample rough_conductor_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    (void)u3;
    BrdfSample s = brdf_sample_none();
    if (wo.z <= RL(0.0)) return s;
    s.wi = reflect_about(wo, mf_sample_h(microfacet_of(m), wo, u1, u2));
    return reflection_sample(s.wi, rough_conductor_eval(m, wo, s.wi),
                             rough_conductor_pdf(m, wo, s.wi));
}
#endif
