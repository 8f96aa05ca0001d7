// Building blocks shared by the BRDF models: Fresnel terms, stable transcendental helpers and
// the BRDF parameter and sample records. Local shading frame: z is the normal; wo points to
// the viewer, wi to the light, both unit vectors.
#ifndef TIDE_SHARED_BRDF_COMMON_H
#define TIDE_SHARED_BRDF_COMMON_H
#include "brdf_list.h"  // the models: TIDE_BRDF_<ID>, TIDE_BRDF_TYPES
#include "vec.h"

// Flags (the bits above the type in a material's type word).
#define TIDE_BRDF_F_UNIFORM 1u   // Lambert: uniform instead of cosine-weighted sampling
#define TIDE_BRDF_F_BECKMANN 2u  // rough conductor, plastic, dielectric: Beckmann, not GGX
#define TIDE_BRDF_F_CONDUCTOR \
    4u  // microfacet metals: exact conductor Fresnel (eta, k), not Schlick
#define TIDE_BRDF_F_NONLINEAR 8u   // plastics: Mitsuba's `nonlinear` internal scattering
#define TIDE_BRDF_F_ONE_SIDED 16u  // black from behind, as Mitsuba's opaque BSDFs (TIDE_ONE_SIDED)
// Mitsuba's normalmap and bumpmap around the BRDF (kernels/shared/perturb.h), and their options.
#define TIDE_BRDF_F_NORMAL_MAP 32u
#define TIDE_BRDF_F_BUMP_MAP 64u
#define TIDE_BRDF_F_NO_FLIP 128u          // flip_invalid_normals false
#define TIDE_BRDF_F_NO_SHADOWING 256u     // use_shadowing_function false
#define TIDE_BRDF_F_TWOSIDED_INSIDE 512u  // the map wraps a twosided (not the other way round)
// Anisotropic roughness (alpha_x != alpha_y, or two roughness textures): the frame's tangent is
// dp/du's, as Mitsuba's shading frame (TIDE_ANISO_FRAME; set on the device table only).
#define TIDE_BRDF_F_ANISO 1024u

// Lobes of a sample.
#define TIDE_LOBE_REFLECT 1u
#define TIDE_LOBE_TRANSMIT 2u
#define TIDE_LOBE_DELTA 4u  // a Dirac lobe: never evaluated by next-event estimation

// Exponents above this make the modified-Phong lobe a mirror (delta).
#define TIDE_PHONG_DELTA_EXPONENT RL(1e7)

// A rough plastic's coat table (host/scene/rough_coat.cpp): the coat's transmittance T(mu) at
// mu = 0, 1 / (RES - 1), ..., 1, interpolated linearly, then the diffuse reflectance of its
// inside.
#define TIDE_COAT_RES 64u
#define TIDE_COAT_TABLE_SIZE (TIDE_COAT_RES + 1u)

// A principled material's parameter table (host/scene/materials.cpp, principled and
// principled_thin), after the
// material rows like a coat table; kd is base_color, (ax, ay) the GGX roughness, ior eta.
#define TIDE_PRN_ROUGHNESS 0u
#define TIDE_PRN_METALLIC 1u
#define TIDE_PRN_SPEC_TRANS 2u
#define TIDE_PRN_SPEC_TINT 3u
#define TIDE_PRN_SHEEN 4u
#define TIDE_PRN_SHEEN_TINT 5u
#define TIDE_PRN_FLATNESS 6u
#define TIDE_PRN_CLEARCOAT 7u
#define TIDE_PRN_CC_ALPHA 8u  // the clearcoat's GTR1 roughness, 0.1 to 0.001 by clearcoat_gloss
#define TIDE_PRN_RATE_SPECULAR 9u  // Mitsuba's main_specular_sampling_rate
#define TIDE_PRN_RATE_CLEARCOAT 10u
#define TIDE_PRN_RATE_DIFFUSE 11u
// principledthin's own (its specular_reflectance_sampling_rate is RATE_SPECULAR):
#define TIDE_PRN_DIFF_TRANS 12u  // diff_trans / 2
#define TIDE_PRN_THIN_AX 13u     // the transmission's GGX roughness (ax, ay)
#define TIDE_PRN_THIN_AY 14u
#define TIDE_PRN_RATE_TRANSMIT 15u    // specular_transmittance_sampling_rate
#define TIDE_PRN_RATE_DIFF_TRANS 16u  // diffuse_transmittance_sampling_rate
#define TIDE_PRN_TABLE_SIZE 17u

typedef struct {
    uint type, flags;
    Vec3 kd;        // diffuse albedo (Lambert, Phong, plastic base)
    Vec3 ks;        // specular: mirror tint, Phong ks, Schlick F0
    Vec3 eta, k;    // conductor complex index of refraction per channel
    real exponent;  // Phong and Blinn-Phong exponent
    real ax, ay;    // microfacet roughness along the tangent and the bitangent
    real ior;       // dielectric and plastic coat: inside over outside
    // Rough plastic: its coat table (TIDE_COAT_TABLE_SIZE floats, scene_types.h); principled:
    // its parameter table (TIDE_PRN_TABLE_SIZE floats, read with TIDE_PRINCIPLED).
    TIDE_GLOBAL const float* coat;
#ifdef TIDE_MASK
    real opacity;  // null and mask (mask.h): the chance that a hit scatters, else it is crossed
    int cross;     // the choice of this hit: 1 crosses it
#endif
} BrdfParams;

typedef struct {
    Vec3 wi;
    Vec3 weight;  // f cos / pdf (for a delta lobe: the lobe's throughput); zero on failure
    real pdf;     // solid-angle density; for delta lobes the lobe's selection probability
    uint lobe;    // TIDE_LOBE_* bits, 0 on failure
    real eta;     // relative index crossed (transmission), else 1
} BrdfSample;

TIDE_FN BrdfSample brdf_sample_none(void) {
    BrdfSample s;
    s.wi = vec3(RL(0.0), RL(0.0), RL(1.0));
    s.weight = vec3(RL(0.0), RL(0.0), RL(0.0));
    s.pdf = RL(0.0);
    s.lobe = 0u;
    s.eta = RL(1.0);
    return s;
}

// The record of a sampled non-delta lobe, a reflection or a transmission across relative
// index eta: weight = f cos / pdf. A sample that is not `ok` or has no density (also a NaN
// pdf) is a failed sample.
TIDE_FN BrdfSample lobe_sample(int ok, Vec3 wi, Vec3 f_cos, real pdf, int transmit, real eta) {
    BrdfSample s = brdf_sample_none();
    if (!(ok && pdf > RL(0.0))) return s;
    s.wi = wi;
    s.weight = v_scale(f_cos, RL(1.0) / pdf);
    s.pdf = pdf;
    s.lobe = transmit ? TIDE_LOBE_TRANSMIT : TIDE_LOBE_REFLECT;
    s.eta = transmit ? eta : RL(1.0);
    return s;
}
// A reflection: a direction below the surface is a failed sample.
TIDE_FN BrdfSample reflection_sample(Vec3 wi, Vec3 f_cos, real pdf) {
    return lobe_sample(wi.z > RL(0.0), wi, f_cos, pdf, 0, RL(1.0));
}

TIDE_FN Vec3 reflect_z(Vec3 w) {
    return vec3(-w.x, -w.y, w.z);
}
TIDE_FN real luminance(Vec3 c) {
    return RL(0.2126) * c.x + RL(0.7152) * c.y + RL(0.0722) * c.z;
}
TIDE_FN real clamp01(real x) {
    return fmin(fmax(x, RL(0.0)), RL(1.0));
}
TIDE_FN real safe_sqrt(real x) {
    return fast_sqrt(fmax(x, RL(0.0)));
}

// log(1 - x) for x in [0, 1), accurate for tiny x (huge Phong exponents): a series below 1e-2
// (error < x^5 / 5), the plain form above. No full-precision library calls, so stage kernels
// keep vectorizing.
TIDE_FN real log_one_minus(real x) {
    x = clamp01(x);  // rounding may push sin^2 past 1: log(0) = -inf, not NaN
    real series = -x * (RL(1.0) + x * (RL(0.5) + x * (RL(1.0) / RL(3.0) + x * RL(0.25))));
    return x < RL(1e-2) ? series : fast_log(RL(1.0) - x);
}
// 1 - exp(y) for y <= 0, accurate for tiny |y|.
TIDE_FN real one_minus_exp(real y) {
    real series =
        -y * (RL(1.0) + y * (RL(0.5) + y * (RL(1.0) / RL(6.0) + y * (RL(1.0) / RL(24.0)))));
    return y > -RL(1e-2) ? series : RL(1.0) - fast_exp(y);
}
// c^a for c = cos(theta) given sin^2(theta): exp(a/2 log(1 - sin^2)), stable for huge a.
TIDE_FN real pow_cos(real sin2, real a) {
    return fast_exp(RL(0.5) * a * log_one_minus(sin2));
}

// Exact Fresnel reflectance of a dielectric for unpolarised light. eta = inside / outside;
// cos_i < 0 means the ray arrives from inside. Total internal reflection gives 1.
TIDE_FN real fresnel_dielectric(real cos_i, real eta) {
    real e = cos_i < RL(0.0) ? RL(1.0) / eta : eta;
    real c = fabs(cos_i);
    real sin2_t = (RL(1.0) - c * c) / (e * e);
    real cos_t = safe_sqrt(RL(1.0) - sin2_t);
    real rs = (c - e * cos_t) / (c + e * cos_t);
    real rp = (e * c - cos_t) / (e * c + cos_t);
    return sin2_t >= RL(1.0) ? RL(1.0) : RL(0.5) * (rs * rs + rp * rp);
}

// Exact Fresnel reflectance of a conductor with complex index eta + i k, one channel.
TIDE_FN real fresnel_conductor1(real cos_i, real eta, real k) {
    real c = clamp01(cos_i), c2 = c * c, s2 = RL(1.0) - c2;
    real eta2 = eta * eta, k2 = k * k;
    real t0 = eta2 - k2 - s2;
    real a2b2 = safe_sqrt(t0 * t0 + RL(4.0) * eta2 * k2);
    real t1 = a2b2 + c2;
    real a = safe_sqrt(RL(0.5) * (a2b2 + t0));
    real t2 = RL(2.0) * c * a;
    real rs = (t1 - t2) / (t1 + t2);
    real t3 = c2 * a2b2 + s2 * s2;
    real t4 = t2 * s2;
    real rp = rs * (t3 - t4) / (t3 + t4);
    return clamp01(RL(0.5) * (rp + rs));
}
// The channels are chained through `+ 0.0f * f` (exact: f is finite): three independent copies
// are packed into <3 x float> operations by LLVM's SLP vectorizer, and PoCL's work-item loop
// vectorizer then rejects the kernel ("instruction return type cannot be vectorized"; measured
// on the Blinn-Phong shade kernel).
TIDE_FN Vec3 fresnel_conductor(real cos_i, Vec3 eta, Vec3 k) {
    real fx = fresnel_conductor1(cos_i, eta.x, k.x);
    real fy = fresnel_conductor1(cos_i + RL(0.0) * fx, eta.y, k.y);
    real fz = fresnel_conductor1(cos_i + RL(0.0) * fy, eta.z, k.z);
    return vec3(fx, fy, fz);
}

// Schlick's approximation with an RGB reflectance at normal incidence.
TIDE_FN Vec3 fresnel_schlick(Vec3 f0, real cos_i) {
    real m = RL(1.0) - clamp01(cos_i);
    real m5 = m * m * m * m * m;
    return v_add(f0, v_scale(v_sub(vec3(RL(1.0), RL(1.0), RL(1.0)), f0), m5));
}

// The metal Fresnel term of a material: exact with (eta, k) or Schlick with ks as F0.
TIDE_FN Vec3 fresnel_metal(BrdfParams m, real cos_i) {
    return v_select((m.flags & TIDE_BRDF_F_CONDUCTOR) != 0u, fresnel_conductor(cos_i, m.eta, m.k),
                    fresnel_schlick(m.ks, cos_i));
}
#endif
