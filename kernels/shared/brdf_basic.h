// Lambert, mirror and smooth dielectric.
#ifndef TIDE_SHARED_BRDF_BASIC_H
#define TIDE_SHARED_BRDF_BASIC_H
#include "brdf_common.h"
#include "sampling.h"

// Lambert: f = kd / pi. Cosine-weighted sampling (weight kd) or, with TIDE_BRDF_F_UNIFORM,
// uniform hemisphere sampling (weight 2 kd cos): unbiased, more variance.
TIDE_FN Vec3 lambert_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    real c = wo.z > RL(0.0) && wi.z > RL(0.0) ? wi.z * TIDE_INV_PI : RL(0.0);
    return v_scale(m.kd, c);
}
TIDE_FN real lambert_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    if (wo.z <= RL(0.0) || wi.z <= RL(0.0)) return RL(0.0);
    return (m.flags & TIDE_BRDF_F_UNIFORM) ? RL(0.5) * TIDE_INV_PI : wi.z * TIDE_INV_PI;
}
TIDE_FN BrdfSample lambert_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    (void)u3;
    int uniform = (m.flags & TIDE_BRDF_F_UNIFORM) != 0u;
    Vec3 wi =
        v_select(uniform, sample_uniform_hemisphere(u1, u2), sample_cosine_hemisphere(u1, u2));
    return reflection_sample(wi, lambert_eval(m, wo, wi), lambert_pdf(m, wo, wi));
}

// Mirror: a delta lobe reflecting wo about the normal, tinted by ks.
TIDE_FN BrdfSample mirror_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    (void)u1, (void)u2, (void)u3;
    BrdfSample s = brdf_sample_none();
    if (wo.z <= RL(0.0)) return s;
    s.wi = reflect_z(wo);
    // TIDE_BRDF_F_CONDUCTOR: Mitsuba's conductor, the exact Fresnel term of eta + i k at the
    // angle, tinted by ks; else a mirror of reflectance ks.
    s.weight = v_select((m.flags & TIDE_BRDF_F_CONDUCTOR) != 0u,
                        v_mul(m.ks, fresnel_conductor(wo.z, m.eta, m.k)), m.ks);
    s.pdf = RL(1.0);
    s.lobe = TIDE_LOBE_REFLECT | TIDE_LOBE_DELTA;
    return s;
}

// Smooth dielectric with relative index ior (inside / outside); wo.z < 0 means inside.
// Reflection is chosen with probability F. Radiance carried through a refraction scales by
// 1 / eta^2 (eta: index ratio of the side entered over the side left). u3 picks the lobe.
TIDE_FN BrdfSample dielectric_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    (void)u1, (void)u2;
    real u = u3;
    BrdfSample s = brdf_sample_none();
    real cos_o = wo.z;
    if (cos_o == RL(0.0)) return s;
    real f = fresnel_dielectric(cos_o, m.ior);
    if (u < f) {
        s.wi = reflect_z(wo);
        s.weight = m.ks;
        s.pdf = f;
        s.lobe = TIDE_LOBE_REFLECT | TIDE_LOBE_DELTA;
        return s;
    }
    real eta = cos_o > RL(0.0) ? m.ior : RL(1.0) / m.ior;  // entered over left
    real sin2_t = (RL(1.0) - cos_o * cos_o) / (eta * eta);
    real cos_t = safe_sqrt(RL(1.0) - sin2_t);
    // Refraction: tangential part scaled by 1 / eta, on the other side of the surface.
    s.wi = vec3(-wo.x / eta, -wo.y / eta, cos_o > RL(0.0) ? -cos_t : cos_t);
    s.weight = v_scale(m.ks, RL(1.0) / (eta * eta));
    s.pdf = RL(1.0) - f;
    s.lobe = TIDE_LOBE_TRANSMIT | TIDE_LOBE_DELTA;
    s.eta = eta;
    return s;
}
#endif
