// Thin dielectric (Mitsuba's thindielectric): a slab of index ior (inside / outside) too thin
// to see, with parallel faces. Light reflects at the first face with F, or enters and bounces
// between the faces; summed over the bounces the slab reflects
//   R = F + (1 - F)^2 F / (1 - F^2) = 2 F / (1 + F)
// and transmits 1 - R, leaving in the direction it came from (the two refractions cancel, so
// eta is 1). One delta lobe is sampled with its probability, so both weights are ks.
// Either side is the outside (docs/brdfs.md, Thin dielectric).
#ifndef TIDE_SHARED_BRDF_THIN_H
#define TIDE_SHARED_BRDF_THIN_H
#include "brdf_common.h"

TIDE_FN BrdfSample thin_dielectric_sample(BrdfParams m, Vec3 wo, real u1, real u2, real u3) {
    (void)u1, (void)u2;
    BrdfSample s = brdf_sample_none();
    if (wo.z == RL(0.0)) return s;
    real f = fresnel_dielectric(fabs(wo.z), m.ior);
    real r = f < RL(1.0) ? RL(2.0) * f / (RL(1.0) + f) : RL(1.0);
    int reflect = u3 < r;
    s.wi = v_select(reflect, reflect_z(wo), v_scale(wo, -RL(1.0)));
    s.weight = m.ks;
    s.pdf = reflect ? r : RL(1.0) - r;
    s.lobe =
        reflect ? (TIDE_LOBE_REFLECT | TIDE_LOBE_DELTA) : (TIDE_LOBE_TRANSMIT | TIDE_LOBE_DELTA);
    return s;
}
#endif
