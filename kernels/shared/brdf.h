// The BRDF interface used by the shade kernels and the tests, over every model:
//   brdf_eval(m, wo, wi)   f(wo, wi) |cos(theta_i)| of the non-delta lobes
//   brdf_pdf(m, wo, wi)    solid-angle density with which brdf_sample picks wi (non-delta lobes,
//                          including the lobe selection probabilities)
//   brdf_sample(m, wo, u)  wi, weight = f cos / pdf, pdf and lobe flags
// Note eval includes the cosine (as in Mitsuba): f cos stays finite at grazing angles where f
// alone does not, so the weight is eval / pdf. In a shade kernel specialised to one type,
// m.type is a compile-time constant and the switches fold away.
#ifndef TIDE_SHARED_BRDF_H
#define TIDE_SHARED_BRDF_H
#include "brdf_basic.h"
#include "brdf_common.h"
#include "brdf_microfacet.h"
#include "brdf_phong.h"
#include "brdf_plastic.h"

TIDE_FN Vec3 brdf_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    switch (m.type) {
        case TIDE_BRDF_LAMBERT:
            return lambert_eval(m, wo, wi);
        case TIDE_BRDF_PHONG:
            return phong_eval(m, wo, wi);
        case TIDE_BRDF_BLINN_PHONG:
            return blinn_phong_eval(m, wo, wi);
        case TIDE_BRDF_ROUGH_CONDUCTOR:
            return rough_conductor_eval(m, wo, wi);
        case TIDE_BRDF_PLASTIC:
        case TIDE_BRDF_ROUGH_PLASTIC:
            return plastic_eval(m, wo, wi);
        default:
            return vec3(RL(0.0), RL(0.0), RL(0.0));  // mirror, dielectric: delta lobes only
    }
}

TIDE_FN real brdf_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    switch (m.type) {
        case TIDE_BRDF_LAMBERT:
            return lambert_pdf(m, wo, wi);
        case TIDE_BRDF_PHONG:
            return phong_pdf(m, wo, wi);
        case TIDE_BRDF_BLINN_PHONG:
            return blinn_phong_pdf(m, wo, wi);
        case TIDE_BRDF_ROUGH_CONDUCTOR:
            return rough_conductor_pdf(m, wo, wi);
        case TIDE_BRDF_PLASTIC:
        case TIDE_BRDF_ROUGH_PLASTIC:
            return plastic_pdf(m, wo, wi);
        default:
            return RL(0.0);
    }
}

TIDE_FN BrdfSample brdf_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    switch (m.type) {
        case TIDE_BRDF_LAMBERT:
            return lambert_sample(m, wo, u1, u2);
        case TIDE_BRDF_MIRROR:
            return mirror_sample(m, wo);
        case TIDE_BRDF_DIELECTRIC:
            return dielectric_sample(m, wo, u3);
        case TIDE_BRDF_PHONG:
            return phong_sample(m, wo, u1, u2, u3);
        case TIDE_BRDF_BLINN_PHONG:
            return blinn_phong_sample(m, wo, u1, u2);
        case TIDE_BRDF_ROUGH_CONDUCTOR:
            return rough_conductor_sample(m, wo, u1, u2);
        case TIDE_BRDF_PLASTIC:
        case TIDE_BRDF_ROUGH_PLASTIC:
            return plastic_sample(m, wo, u1, u2, u3);
        default:
            return brdf_sample_none();
    }
}

// Whether a model has any non-delta lobe, i.e. whether next-event estimation applies.
TIDE_FN int brdf_has_smooth_lobe(uint type) {
    return type != TIDE_BRDF_MIRROR && type != TIDE_BRDF_DIELECTRIC;
}
// Whether light passes through (the shading normal must not be flipped to face wo).
TIDE_FN int brdf_is_transmissive(uint type) {
    return type == TIDE_BRDF_DIELECTRIC;
}
#endif
