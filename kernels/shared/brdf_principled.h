// Mitsuba 3's principled BSDF (Burley's Disney model as Mitsuba computes it; docs/brdfs.md,
// "Principled"), with base colour kd, GGX roughness (ax, ay), index ior and the parameter table
// m.coat (TIDE_PRN_*, brdf_common.h). With bsdf = (1 - metallic) spec_trans and
// brdf = (1 - metallic) (1 - spec_trans), f cos is the sum of
//   main reflection    Fp D G1(wo) G1(wi) / (4 |cos_o|), Fp the principled Fresnel blend
//                      (dielectric, metallic and tinted Schlick terms; bsdf F from inside)
//   main transmission  sqrt(kd) bsdf (1 - F) D G |wo.h wi.h| / (|cos_o| (wo.h + eta wi.h)^2)
//   clearcoat          clearcoat / 4 F_schlick(0.04) D_gtr1 G_cc cos_i   (front side only)
//   diffuse            brdf kd / pi (retro-reflective Disney diffuse, flattened by flatness)
//                      cos_i, and sheen (1 - metallic) F_schlick(h.wi) tint cos_i (front only)
// The half vector h and the pair's validity are the rough dielectric's (brdf_rough_dielectric.h),
// whose transport conventions this model shares (principled_trans is transmissive).
// Sampling picks diffuse, clearcoat or the main lobes with Mitsuba's weights; a visible normal
// of the main lobes then reflects or refracts with the dielectric F at that normal.
// principledthin (Mitsuba's thin sheet) follows at the end, sharing the diffuse lobe and table.
#ifndef TIDE_SHARED_BRDF_PRINCIPLED_H
#define TIDE_SHARED_BRDF_PRINCIPLED_H
#include "brdf_common.h"
#include "brdf_microfacet.h"
#include "brdf_rough_dielectric.h"
#include "sampling.h"

typedef struct {
    real rough, metallic, spec_tint, sheen, sheen_tint, flat, cc, cc_alpha;
    real brdf, bsdf;         // the weights of the reflecting and the transmitting main lobes
    real w_diff, w_cc, w_s;  // lobe selection weights for wo's side (unnormalised)
} Principled;

TIDE_FN Principled principled_of(BrdfParams m, real cos_o) {
    Principled q;
    q.rough = (real)m.coat[TIDE_PRN_ROUGHNESS];
    q.metallic = (real)m.coat[TIDE_PRN_METALLIC];
    q.spec_tint = (real)m.coat[TIDE_PRN_SPEC_TINT];
    q.sheen = (real)m.coat[TIDE_PRN_SHEEN];
    q.sheen_tint = (real)m.coat[TIDE_PRN_SHEEN_TINT];
    q.flat = (real)m.coat[TIDE_PRN_FLATNESS];
    q.cc = (real)m.coat[TIDE_PRN_CLEARCOAT];
    q.cc_alpha = (real)m.coat[TIDE_PRN_CC_ALPHA];
    real trans = (real)m.coat[TIDE_PRN_SPEC_TRANS];
    q.brdf = (RL(1.0) - q.metallic) * (RL(1.0) - trans);
    q.bsdf = (RL(1.0) - q.metallic) * trans;
    // Inside, only the main lobes (reflection and refraction) are sampled.
    int front = cos_o > RL(0.0);
    q.w_diff = front ? q.brdf * (real)m.coat[TIDE_PRN_RATE_DIFFUSE] : RL(0.0);
    q.w_cc = front ? RL(0.25) * q.cc * (real)m.coat[TIDE_PRN_RATE_CLEARCOAT] : RL(0.0);
    q.w_s = front ? (real)m.coat[TIDE_PRN_RATE_SPECULAR] : RL(1.0);
    return q;
}

// Schlick's weight (1 - c)^5 for c clamped to [0, 1].
TIDE_FN real schlick_weight(real c) {
    real x = clamp01(RL(1.0) - c);
    real x2 = x * x;
    return x2 * x2 * x;
}

// The Schlick weight at the facet cosine c from the front: of c itself where the far side is
// denser (eta > 1), else of the refracted cosine (1 at total internal reflection).
TIDE_FN real principled_schlick(real c, real eta) {
    real cos_t = safe_sqrt(RL(1.0) - (RL(1.0) - c * c) / (eta * eta));
    return schlick_weight(eta > RL(1.0) ? fabs(c) : cos_t);
}

// kd over its luminance (1 for black): the tint of spec_tint and sheen_tint.
TIDE_FN Vec3 principled_tint(Vec3 kd) {
    real l = luminance(kd);
    return l > RL(0.0) ? v_scale(kd, RL(1.0) / l) : vec3(RL(1.0), RL(1.0), RL(1.0));
}

// The main reflection's Fresnel term from the front: the dielectric F of the untinted part,
// and a Schlick blend from R0 (metallic kd and the tinted dielectric r0) to the lobe weights.
TIDE_FN Vec3 principled_fresnel(BrdfParams m, Principled q, real f, real vh) {
    real t = (RL(1.0) - q.metallic) * q.spec_tint;
    real r = (m.ior - RL(1.0)) / (m.ior + RL(1.0));
    Vec3 r0 = v_add(v_scale(m.kd, q.metallic), v_scale(principled_tint(m.kd), t * r * r));
    real w = principled_schlick(vh, m.ior);
    real front = (RL(1.0) - q.metallic) * (RL(1.0) - q.spec_tint) * f + (q.metallic + t) * w;
    Vec3 c = v_scale(r0, RL(1.0) - w);
    return vec3(c.x + front, c.y + front, c.z + front);
}

// GTR1, the clearcoat's distribution of normals: D(h) = (a^2 - 1) / (pi log(a^2) ((a^2 - 1)
// cos_h^2 + 1)); normals are sampled with density D cos_h.
TIDE_FN real gtr1_d(real alpha, real cos_h) {
    real a2 = alpha * alpha;
    return (a2 - RL(1.0)) / (TIDE_PI * fast_log(a2) * ((a2 - RL(1.0)) * cos_h * cos_h + RL(1.0)));
}
TIDE_FN Vec3 gtr1_sample(real alpha, real u1, real u2) {
    real a2 = alpha * alpha;
    real cos2 = (fast_exp((RL(1.0) - u2) * fast_log(a2)) - RL(1.0)) / (a2 - RL(1.0));
    cos2 = clamp01(cos2);
    return direction_around(vec3(RL(0.0), RL(0.0), RL(1.0)), RL(1.0) - cos2, fast_sqrt(cos2),
                            RL(2.0) * TIDE_PI * u1);
}
// The clearcoat's masking: a GGX G1 of roughness 0.25 for each direction.
TIDE_FN real clearcoat_g1(Vec3 w) {
    real z2 = w.z * w.z;
    real t2 = (RL(1.0) - z2) / fmax(z2, RL(1e-20));
    return RL(2.0) / (RL(1.0) + fast_sqrt(RL(1.0) + RL(0.0625) * t2));
}

// Diffuse, retro-reflection, flatness's fake subsurface and sheen: front-side reflection, the
// diffuse part weighted by `weight` (none where it is 0, sheen included), sheen by `sheen`.
TIDE_FN Vec3 principled_diffuse(BrdfParams m, Principled q, real weight, real sheen_w, Vec3 wo,
                                Vec3 wi, Vec3 h) {
    real fo = schlick_weight(wi.z), fi = schlick_weight(wo.z);
    real cd = v_dot(h, wi);
    real rr = RL(2.0) * q.rough * cd * cd;
    real diff = (RL(1.0) - RL(0.5) * fi) * (RL(1.0) - RL(0.5) * fo);
    real retro = rr * (fo + fi + fo * fi * (rr - RL(1.0)));
    real s90 = RL(0.5) * rr;
    real fss = (RL(1.0) + (s90 - RL(1.0)) * fo) * (RL(1.0) + (s90 - RL(1.0)) * fi);
    real ss = RL(1.25) * (fss * (RL(1.0) / (wi.z + wo.z) - RL(0.5)) + RL(0.5));
    real k = weight * wi.z * TIDE_INV_PI * ((diff + retro) * (RL(1.0) - q.flat) + ss * q.flat);
    Vec3 f = v_scale(m.kd, weight > RL(0.0) ? k : RL(0.0));
    // Sheen, tinted towards kd's hue; part of the diffuse lobe (none without it).
    Vec3 tint = principled_tint(m.kd);
    real s = sheen_w * schlick_weight(fabs(cd)) * wi.z;
    s = weight > RL(0.0) ? s : RL(0.0);
    Vec3 sheen = v_add(vec3(RL(1.0), RL(1.0), RL(1.0)),
                       v_scale(v_sub(tint, vec3(RL(1.0), RL(1.0), RL(1.0))), q.sheen_tint));
    return v_add(f, v_scale(sheen, s));
}

TIDE_FN Vec3 principled_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    RoughDielectricPair p = rough_dielectric_pair(m, wo, wi);
    Vec3 zero = vec3(RL(0.0), RL(0.0), RL(0.0));
    if (!p.valid) return zero;
    Principled q = principled_of(m, wo.z);
    int front = wo.z > RL(0.0);
    Microfacet d = microfacet_of(m);
    real f = fresnel_dielectric(p.vh, m.ior);
    real dg = mf_d(d, p.h) * mf_g1(d, wo) * mf_g1(d, wi) / fabs(wo.z);
    if (!p.reflect) {
        real den = p.vh + p.eta * p.lh;
        real k = q.bsdf * (RL(1.0) - f) * dg * fabs(p.vh * p.lh) / (den * den);
        Vec3 c = vec3(safe_sqrt(m.kd.x), safe_sqrt(m.kd.y), safe_sqrt(m.kd.z));
        return f < RL(1.0) && q.bsdf > RL(0.0) ? v_scale(c, k) : zero;
    }
    Vec3 fp = front ? principled_fresnel(m, q, f, p.vh) : vec3(q.bsdf * f, q.bsdf * f, q.bsdf * f);
    Vec3 spec = v_scale(fp, f > RL(0.0) ? RL(0.25) * dg : RL(0.0));
    if (!front) return spec;
    real cc = q.cc * RL(0.25) * (RL(0.04) + RL(0.96) * principled_schlick(p.vh, m.ior)) *
              gtr1_d(q.cc_alpha, p.h.z) * clearcoat_g1(wo) * clearcoat_g1(wi) * wi.z;
    spec = v_add(spec, vec3(cc, cc, cc));
    real sheen = q.sheen * (RL(1.0) - q.metallic);
    return v_add(spec, principled_diffuse(m, q, q.brdf, sheen, wo, wi, p.h));
}

TIDE_FN real principled_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    RoughDielectricPair p = rough_dielectric_pair(m, wo, wi);
    if (!p.valid) return RL(0.0);
    Principled q = principled_of(m, wo.z);
    int front = wo.z > RL(0.0);
    if (!front && q.bsdf <= RL(0.0)) return RL(0.0);  // nothing scatters inside
    real inv = RL(1.0) / (q.w_diff + q.w_cc + q.w_s);
    real f = fresnel_dielectric(p.vh, m.ior);
    // The main lobes' split at this h: refraction bsdf (1 - F) from the front, 1 - F inside.
    real refract = (front ? q.bsdf : RL(1.0)) * (RL(1.0) - f);
    real share = p.reflect ? RL(1.0) - refract : refract;
    real den = p.vh + p.eta * p.lh;
    real jac =
        p.reflect ? RL(1.0) / (RL(4.0) * fabs(p.lh)) : p.eta * p.eta * fabs(p.lh) / (den * den);
    Vec3 wv = v_scale(wo, front ? RL(1.0) : -RL(1.0));
    real pdf = q.w_s * share * mf_pdf_h(microfacet_of(m), wv, p.h) * jac;
    if (!p.reflect || !front) return pdf * inv;
    pdf += q.w_diff * wi.z * TIDE_INV_PI;
    pdf += q.w_cc > RL(0.0) ? q.w_cc * gtr1_d(q.cc_alpha, p.h.z) * p.h.z * jac : RL(0.0);
    return pdf * inv;
}

// u3 picks the lobe (diffuse, clearcoat, main) and, rescaled within the main lobes' share,
// reflection or refraction; u1, u2 draw the direction.
TIDE_FN BrdfSample principled_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    BrdfSample s = brdf_sample_none();
    Principled q = principled_of(m, wo.z);
    int front = wo.z > RL(0.0);
    if (wo.z == RL(0.0) || (!front && q.bsdf <= RL(0.0))) return s;
    real x = u3 * (q.w_diff + q.w_cc + q.w_s);
    Vec3 wi = sample_cosine_hemisphere(u1, u2);
    int transmit = 0;
    real eta = RL(1.0), sin2_t = RL(0.0);
    if (x >= q.w_diff && x < q.w_diff + q.w_cc) {
        wi = reflect_about(wo, gtr1_sample(q.cc_alpha, u1, u2));
    } else if (x >= q.w_diff + q.w_cc) {
        Vec3 h = mf_sample_h(microfacet_of(m), v_scale(wo, front ? RL(1.0) : -RL(1.0)), u1, u2);
        real f = fresnel_dielectric(v_dot(wo, h), m.ior);
        real v = (x - q.w_diff - q.w_cc) / q.w_s;
        transmit = v < (front ? q.bsdf : RL(1.0)) * (RL(1.0) - f);
        wi = transmit ? refract_about(wo, h, m.ior, &eta, &sin2_t) : reflect_about(wo, h);
    }
    // Each lobe leaves on its side (else the pair belongs to another lobe: a failed sample).
    int ok = transmit ? wi.z * wo.z < RL(0.0) && sin2_t < RL(1.0) : wi.z * wo.z > RL(0.0);
    return lobe_sample(ok, wi, principled_eval(m, wo, wi), principled_pdf(m, wo, wi), transmit,
                       eta);
}

// The transmissive variant (spec_trans > 0: the normal keeps its winding) is the same code.
TIDE_FN Vec3 principled_trans_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    return principled_eval(m, wo, wi);
}
TIDE_FN real principled_trans_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    return principled_pdf(m, wo, wi);
}
TIDE_FN BrdfSample principled_trans_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    return principled_sample(m, wo, u1, u2, u3);
}
// ---- principledthin: Mitsuba's thin principled (docs/brdfs.md, "Principled thin") -----------
// A two-sided sheet: both sides alike (wo turned to +z, wi with it), light passes straight
// through (eta 1). With t = spec_trans and d = diff_trans / 2, f cos is the sum of
//   reflection     t Ft D G1(wo) G1(wi) / (4 cos_o), Ft the dielectric F blended towards a
//                  tinted Schlick term by spec_tint, h = normalize(wo + wi)
//   transmission   t kd (1 - F) D' G1'(wo) G1'(wi) / (4 cos_o), D' of the roughness scaled by
//                  0.65 eta - 0.35, h = normalize(wo + wi mirrored to wo's side)
//   diffuse        principled's diffuse and sheen weighted (1 - t)(1 - d), reflection only
//   diffuse trans  (1 - t) d kd / pi |cos_i|
typedef struct {
    Vec3 h;                    // of wo and wi mirrored to wo's side
    Vec3 wo, wi;               // turned so that wo.z > 0
    real w_r, w_t, w_d, w_dt;  // lobe selection weights: reflection, transmission, diffuse both
    int reflect, valid;        // valid: wo.h > 0 and wi.h on the side of its lobe
} ThinPair;

TIDE_FN ThinPair thin_pair(BrdfParams m, Vec3 wo, Vec3 wi) {
    ThinPair p;
    real s = wo.z < RL(0.0) ? -RL(1.0) : RL(1.0);
    p.wo = v_scale(wo, s);
    p.wi = v_scale(wi, s);
    p.reflect = p.wi.z > RL(0.0);
    p.h = v_normalize(v_add(p.wo, vec3(p.wi.x, p.wi.y, fabs(p.wi.z))));
    real lh = v_dot(p.wi, p.h);
    p.valid = wo.z != RL(0.0) && p.wi.z != RL(0.0) && v_dot(p.wo, p.h) > RL(0.0) &&
              (p.reflect ? lh > RL(0.0) : lh < RL(0.0));
    real t = (real)m.coat[TIDE_PRN_SPEC_TRANS], d = (real)m.coat[TIDE_PRN_DIFF_TRANS];
    p.w_r = RL(0.5) * t * (real)m.coat[TIDE_PRN_RATE_SPECULAR];
    p.w_t = RL(0.5) * t * (real)m.coat[TIDE_PRN_RATE_TRANSMIT];
    p.w_d = (RL(1.0) - t) * (RL(1.0) - d) * (real)m.coat[TIDE_PRN_RATE_DIFFUSE];
    p.w_dt = (RL(1.0) - t) * d * (real)m.coat[TIDE_PRN_RATE_DIFF_TRANS];
    return p;
}

// The transmission's distribution: the roughness scaled by 0.65 eta - 0.35 (its alphas in the
// table).
TIDE_FN Microfacet thin_transmission(BrdfParams m) {
    BrdfParams s = m;
    s.ax = (real)m.coat[TIDE_PRN_THIN_AX];
    s.ay = (real)m.coat[TIDE_PRN_THIN_AY];
    return microfacet_of(s);
}

TIDE_FN Vec3 principled_thin_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    ThinPair p = thin_pair(m, wo, wi);
    Principled q = principled_of(m, RL(1.0));
    real t = (real)m.coat[TIDE_PRN_SPEC_TRANS], d = (real)m.coat[TIDE_PRN_DIFF_TRANS];
    Vec3 zero = vec3(RL(0.0), RL(0.0), RL(0.0));
    if (wo.z == RL(0.0) || p.wi.z == RL(0.0)) return zero;
    real vh = v_dot(p.wo, p.h), f = fresnel_dielectric(vh, m.ior);
    Microfacet dist = p.reflect ? microfacet_of(m) : thin_transmission(m);
    real dg = mf_d(dist, p.h) * mf_g1(dist, p.wo) * mf_g1(dist, p.wi) / (RL(4.0) * p.wo.z);
    dg = p.valid && t > RL(0.0) ? t * dg : RL(0.0);
    if (!p.reflect) {
        real dt = (RL(1.0) - t) * d * TIDE_INV_PI * fabs(p.wi.z);
        real k = (RL(1.0) - f) * dg + (d > RL(0.0) ? dt : RL(0.0));
        return v_scale(m.kd, k);
    }
    // Reflection: F towards the tinted Schlick term r0 kd / lum(kd) by spec_tint.
    real r = (m.ior - RL(1.0)) / (m.ior + RL(1.0)), w = principled_schlick(vh, m.ior);
    Vec3 f0 = v_scale(principled_tint(m.kd), r * r);
    Vec3 fs = v_add(v_scale(f0, RL(1.0) - w), vec3(w, w, w));
    real fd = f * (RL(1.0) - q.spec_tint);
    Vec3 ft = v_add(v_scale(fs, q.spec_tint), vec3(fd, fd, fd));
    real weight = (RL(1.0) - t) * (RL(1.0) - d);
    Vec3 diffuse = principled_diffuse(m, q, weight, q.sheen * weight, p.wo, p.wi, p.h);
    return v_add(v_scale(ft, dg), diffuse);
}

TIDE_FN real principled_thin_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    ThinPair p = thin_pair(m, wo, wi);
    if (wo.z == RL(0.0) || p.wi.z == RL(0.0)) return RL(0.0);
    real inv = RL(1.0) / (p.w_r + p.w_t + p.w_d + p.w_dt);
    Microfacet dist = p.reflect ? microfacet_of(m) : thin_transmission(m);
    real spec = (p.reflect ? p.w_r : p.w_t) * mf_pdf_h(dist, p.wo, p.h) /
                (RL(4.0) * fabs(v_dot(vec3(p.wi.x, p.wi.y, fabs(p.wi.z)), p.h)));
    spec = p.valid && p.w_r + p.w_t > RL(0.0) ? spec : RL(0.0);
    return (spec + (p.reflect ? p.w_d : p.w_dt) * fabs(p.wi.z) * TIDE_INV_PI) * inv;
}

// u3 picks reflection, transmission, diffuse reflection or diffuse transmission.
TIDE_FN BrdfSample principled_thin_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    BrdfSample s = brdf_sample_none();
    if (wo.z == RL(0.0)) return s;
    ThinPair p = thin_pair(m, wo, wo);  // its weights and wo turned up
    real x = u3 * (p.w_r + p.w_t + p.w_d + p.w_dt);
    int spec = x < p.w_r + p.w_t, transmit = x >= p.w_r && (spec || x >= p.w_r + p.w_t + p.w_d);
    Vec3 w = sample_cosine_hemisphere(u1, u2);
    Vec3 h = vec3(RL(0.0), RL(0.0), RL(1.0));
    if (spec) {
        h = mf_sample_h(transmit ? thin_transmission(m) : microfacet_of(m), p.wo, u1, u2);
        w = reflect_about(p.wo, h);
    }
    // Transmission mirrors its direction through the sheet; a specular one must then leave
    // the facet from behind (else the pair belongs to no lobe: a failed sample).
    int ok = w.z > RL(0.0);
    w = transmit ? vec3(w.x, w.y, -w.z) : w;
    ok = ok && (!(spec && transmit) || v_dot(w, h) < RL(0.0));
    Vec3 wi = v_scale(w, wo.z < RL(0.0) ? -RL(1.0) : RL(1.0));
    return lobe_sample(ok, wi, principled_thin_eval(m, wo, wi), principled_thin_pdf(m, wo, wi),
                       transmit, RL(1.0));
}
#endif
