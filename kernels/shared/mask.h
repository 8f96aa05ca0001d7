// Mitsuba's null and mask BSDFs, compiled in with TIDE_MASK (docs/brdfs.md, "null and mask").
// A material has an opacity (BrdfParams::opacity: 1 for every model, 0 for null, a mask's
// constant or texture): at a hit the path scatters by the material's model with that
// probability, else it crosses the surface as if it were not there. Next-event estimation at
// the hit sees the model's eval and pdf times the opacity; shadow rays are blocked by every
// surface, masked or not, as in Mitsuba (the light behind a mask arrives through crossings).
// A crossing is a bounce: the depth grows by one and the next hit gets no MIS (a delta lobe).
// Around a normalmap or bumpmap (TIDE_MASK_PERTURB: a material with both) the crossing is
// still straight on with weight 1: shade_path.h's bsdf_bounce keeps the map's checks and
// shadowing function (perturb.h) for the nested BSDF's samples only.
//
// With TIDE_MASK_SEEN (a scene with masks and no visible environment) a sample counts only when
// its path made a sample that was not a crossing, or stopped at max_depth on an emitter's shape
// (not with hide_emitters): otherwise its radiance is dropped (the film still counts it), as
// Mitsuba does (docs/brdfs.md has the measurements).
#ifndef TIDE_SHARED_MASK_H
#define TIDE_SHARED_MASK_H
#include "brdf_common.h"
#include "path_state.h"
#include "sampler.h"

#ifdef TIDE_MASK
// Whether this hit is crossed: a uniform of its own dimension group against the opacity (0
// always crosses, 1 never). Only where the path may go on (`bounce`).
TIDE_FN int mask_crosses(real opacity, int bounce, uint seed, uint pixel, uint sample, uint depth) {
    Rand4 r = sample_rand4(seed, pixel, sample, depth, TIDE_RNG_MASK);
    return bounce && r.a >= opacity;
}

// The sample of the mask around the model's sample s: a crossing goes straight on (wi = -wo,
// weight 1, a delta lobe of probability 1 - opacity, eta 1); otherwise the model's sample,
// whose density is scaled by the chance of choosing it. Component-wise selects (a whole-struct
// one stops the vectorizer).
TIDE_FN BrdfSample mask_sample(BrdfSample s, Vec3 wo, real opacity, int cross) {
    s.wi = v_select(cross, v_neg(wo), s.wi);
    s.weight = v_select(cross, vec3(RL(1.0), RL(1.0), RL(1.0)), s.weight);
    s.pdf = cross ? RL(1.0) - opacity : s.pdf * opacity;
    s.lobe = cross ? (TIDE_LOBE_TRANSMIT | TIDE_LOBE_DELTA) : s.lobe;
    s.eta = cross ? RL(1.0) : s.eta;
    return s;
}
#endif

#ifdef TIDE_MASK_SEEN
// TIDE_PATH_SEEN for this hit: the path samples a direction that does not cross (`bounce`
// before the one-sided test, as a failed sample counts too), or it stops at max_depth
// (`hit && !bounce`) on a shape that has an emitter.
TIDE_FN uint mask_seen(int hit, int bounce, int cross, Vec3 le) {
    int stop_on_emitter = hit && !bounce && v_max_component(le) > RL(0.0);
#ifdef TIDE_HIDE_EMITTERS
    stop_on_emitter = 0;
#endif
    return (bounce && !cross) || stop_on_emitter ? TIDE_PATH_SEEN : 0u;
}
#endif
#endif
