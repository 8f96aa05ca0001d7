// The BRDF interface used by the shade kernels and the tests, over every model of the registry
// (brdf_list.h):
//   brdf_eval(m, wo, wi)   f(wo, wi) |cos(theta_i)| of the non-delta lobes
//   brdf_pdf(m, wo, wi)    solid-angle density with which brdf_sample picks wi (non-delta lobes,
//                          including the lobe selection probabilities)
//   brdf_sample(m, wo, u)  wi, weight = f cos / pdf, pdf and lobe flags
// Note eval includes the cosine (as in Mitsuba): f cos stays finite at grazing angles where f
// alone does not, so the weight is eval / pdf. In a shade kernel specialised to one type,
// m.type is a compile-time constant and the switches fold away. Formulas: docs/brdfs.md.
#ifndef TIDE_SHARED_BRDF_H
#define TIDE_SHARED_BRDF_H
#include "brdf_basic.h"
#include "brdf_common.h"
#include "brdf_list.h"
#include "brdf_microfacet.h"
#include "brdf_phong.h"
#include "brdf_plastic.h"
#include "brdf_principled.h"
#include "brdf_rough_dielectric.h"
#include "brdf_thin.h"

// One case per model; delta-only models (smooth 0) have neither eval nor pdf.
#define TIDE_BRDF_EVAL_1(name) return name##_eval(m, wo, wi);
#define TIDE_BRDF_EVAL_0(name) break;
#define TIDE_BRDF_PDF_1(name) return name##_pdf(m, wo, wi);
#define TIDE_BRDF_PDF_0(name) break;
#define TIDE_BRDF_EVAL_CASE_(ID, name, smooth, transmissive) \
    case TIDE_BRDF_##ID:                                     \
        TIDE_BRDF_EVAL_##smooth(name)
#define TIDE_BRDF_PDF_CASE_(ID, name, smooth, transmissive) \
    case TIDE_BRDF_##ID:                                    \
        TIDE_BRDF_PDF_##smooth(name)
#define TIDE_BRDF_SAMPLE_CASE_(ID, name, smooth, transmissive) \
    case TIDE_BRDF_##ID:                                       \
        return name##_sample(m, wo, u1, u2, u3);

TIDE_FN Vec3 brdf_eval(BrdfParams m, Vec3 wo, Vec3 wi) {
    switch (m.type) {
        TIDE_BRDF_LIST(TIDE_BRDF_EVAL_CASE_)
        default:
            break;
    }
    return vec3(RL(0.0), RL(0.0), RL(0.0));  // delta lobes only
}

TIDE_FN real brdf_pdf(BrdfParams m, Vec3 wo, Vec3 wi) {
    switch (m.type) {
        TIDE_BRDF_LIST(TIDE_BRDF_PDF_CASE_)
        default:
            break;
    }
    return RL(0.0);
}

TIDE_FN BrdfSample brdf_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    switch (m.type) {
        TIDE_BRDF_LIST(TIDE_BRDF_SAMPLE_CASE_)
        default:
            return brdf_sample_none();
    }
}

// The list's columns as bit masks over the type ids.
#define TIDE_BRDF_SMOOTH_BIT_(ID, name, smooth, transmissive) | ((smooth##u) << TIDE_BRDF_##ID)
#define TIDE_BRDF_TRANSMISSIVE_BIT_(ID, name, smooth, transmissive) \
    | ((transmissive##u) << TIDE_BRDF_##ID)
// Whether a model has any non-delta lobe, i.e. whether next-event estimation applies.
TIDE_FN int brdf_has_smooth_lobe(uint type) {
    return ((0u TIDE_BRDF_LIST(TIDE_BRDF_SMOOTH_BIT_)) >> type) & 1u;
}
// Whether light passes through (the shading normal must not be flipped to face wo).
TIDE_FN int brdf_is_transmissive(uint type) {
    return ((0u TIDE_BRDF_LIST(TIDE_BRDF_TRANSMISSIVE_BIT_)) >> type) & 1u;
}
#endif
