// Lambert, mirror and smooth dielectric.
#ifndef TIDE_SHARED_BRDF_BASIC_H
#define TIDE_SHARED_BRDF_BASIC_H
#include "brdf_common.h"
#include "sampling.h"

// Lambert: f = kd / pi. Cosine-weighted sampling (weight kd) or, with TIDE_BRDF_F_UNIFORM,
// uniform hemisphere sampling (weight 2 kd cos): unbiased, more variance.
TIDE_FN Vec3 lambert_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    float c = wo.z > 0.0f && wi.z > 0.0f ? wi.z * TIDE_INV_PI : 0.0f;
    return v_scale(m.kd, c);
}
TIDE_FN float lambert_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    return (m.flags & TIDE_BRDF_F_UNIFORM) ? 0.5f * TIDE_INV_PI : wi.z * TIDE_INV_PI;
}
TIDE_FN BrdfSample lambert_sample(BrdfParams m, Vec3 wo, float u1, float u2) {
    int uniform = (m.flags & TIDE_BRDF_F_UNIFORM) != 0u;
    Vec3 wi =
        v_select(uniform, sample_uniform_hemisphere(u1, u2), sample_cosine_hemisphere(u1, u2));
    return reflection_sample(wi, lambert_eval(m, wo, wi), lambert_pdf(m, wo, wi));
}

// Mirror: a delta lobe reflecting wo about the normal, tinted by ks.
TIDE_FN BrdfSample mirror_sample(BrdfParams m, Vec3 wo) {
    BrdfSample s = brdf_sample_none();
    if (wo.z <= 0.0f) return s;
    s.wi = reflect_z(wo);
    s.weight = m.ks;
    s.pdf = 1.0f;
    s.lobe = TIDE_LOBE_REFLECT | TIDE_LOBE_DELTA;
    return s;
}

// Smooth dielectric with relative index ior (inside / outside); wo.z < 0 means inside.
// Reflection is chosen with probability F. Radiance carried through a refraction scales by
// 1 / eta^2 (eta: index ratio of the side entered over the side left).
TIDE_FN BrdfSample dielectric_sample(BrdfParams m, Vec3 wo, float u) {
    BrdfSample s = brdf_sample_none();
    float cos_o = wo.z;
    if (cos_o == 0.0f) return s;
    float f = fresnel_dielectric(cos_o, m.ior);
    if (u < f) {
        s.wi = reflect_z(wo);
        s.weight = m.ks;
        s.pdf = f;
        s.lobe = TIDE_LOBE_REFLECT | TIDE_LOBE_DELTA;
        return s;
    }
    float eta = cos_o > 0.0f ? m.ior : 1.0f / m.ior;  // entered over left
    float sin2_t = (1.0f - cos_o * cos_o) / (eta * eta);
    float cos_t = safe_sqrt(1.0f - sin2_t);
    // Refraction: tangential part scaled by 1 / eta, on the other side of the surface.
    s.wi = vec3(-wo.x / eta, -wo.y / eta, cos_o > 0.0f ? -cos_t : cos_t);
    s.weight = v_scale(m.ks, 1.0f / (eta * eta));
    s.pdf = 1.0f - f;
    s.lobe = TIDE_LOBE_TRANSMIT | TIDE_LOBE_DELTA;
    s.eta = eta;
    return s;
}
#endif
