// Light BVH traversal (host/scene/light_bvh.h builds it): picking a light by importance at a
// shading point in logarithmic time, and the probability of having picked a given one.
#ifndef TIDE_SHARED_LIGHT_BVH_H
#define TIDE_SHARED_LIGHT_BVH_H
#include "sampling.h"
#include "scene_types.h"

// Node fields (float, field-major). An inner node's left child is the next node, its right
// child is node CHILD; a leaf's CHILD is its light row.
#define TIDE_LBVH_LO 0u
#define TIDE_LBVH_HI 3u
#define TIDE_LBVH_AXIS 6u
#define TIDE_LBVH_COS_O 9u  // cone of normals: cosine of its half-angle
#define TIDE_LBVH_POWER 10u
#define TIDE_LBVH_CHILD 11u
#define TIDE_LBVH_LEAF 12u
#define TIDE_LBVH_FIELDS 13u
#define TIDE_LBVH_MAX_DEPTH 32

// Importance of node k at point x with normal n (pbrt-v4's LightBounds::Importance, one-sided
// receivers): power x cos(theta') / d^2 x cos(theta_i'), where theta' is the angle from the
// cone of normals to x less the angle the box subtends, and theta_i' the angle from n to the
// box likewise. Zero only where no light of the node can reach x's upper hemisphere.
TIDE_FN real lbvh_importance(TIDE_GLOBAL const float* t, uint nc, uint k, Vec3 x, Vec3 n) {
    Vec3 lo = soa_vec3(t, nc, TIDE_LBVH_LO, k), hi = soa_vec3(t, nc, TIDE_LBVH_HI, k);
    Vec3 c = v_scale(v_add(lo, hi), RL(0.5));
    real r2 = RL(0.25) * v_length2(v_sub(hi, lo));
    Vec3 d = v_sub(x, c);
    real d2 = v_length2(d);
    real dist2 = fmax(d2, r2);  // inside or near the box: bounded, as pbrt-v4
    Vec3 wi = v_scale(d, fast_rsqrt(fmax(d2, RL(1e-30))));
    // Directions the box subtends from x: everything from inside.
    real sin2_b = d2 > r2 ? r2 / d2 : RL(1.0);
    real cos_b = d2 > r2 ? sqrt(RL(1.0) - sin2_b) : -RL(1.0), sin_b = sqrt(sin2_b);
    Vec3 axis = soa_vec3(t, nc, TIDE_LBVH_AXIS, k);
    real cos_o = TIDE_SOA(t, nc, TIDE_LBVH_COS_O, k),
         sin_o = sqrt(fmax(RL(0.0), RL(1.0) - cos_o * cos_o));
    real cos_w = v_dot(axis, wi), sin_w = sqrt(fmax(RL(0.0), RL(1.0) - cos_w * cos_w));
    real cos_x = cos_sub_clamped(sin_w, cos_w, sin_o, cos_o);
    real sin_x = sin_sub_clamped(sin_w, cos_w, sin_o, cos_o);
    real cos_p = cos_sub_clamped(sin_x, cos_x, sin_b, cos_b);
    // One-sided emitters radiate within 90 degrees of their normal.
    real cos_i = -v_dot(n, wi), sin_i = sqrt(fmax(RL(0.0), RL(1.0) - cos_i * cos_i));
    real cos_ip = cos_sub_clamped(sin_i, cos_i, sin_b, cos_b);
    real power = TIDE_SOA(t, nc, TIDE_LBVH_POWER, k);
    return cos_p > RL(0.0) && cos_ip > RL(0.0) ? power * cos_p * cos_ip / dist2 : RL(0.0);
}

// Descends from the root choosing children in proportion to their importance; returns the
// light row, or TIDE_NO_LIGHT where nothing can contribute; *prob gets its probability.
TIDE_FN uint lbvh_pick(TIDE_GLOBAL const float* t, uint nc, Vec3 x, Vec3 n, real u, real* prob) {
    uint k = 0u;
    real p = RL(1.0);
    for (int depth = 0; depth <= TIDE_LBVH_MAX_DEPTH; ++depth) {
        if (TIDE_SOA(t, nc, TIDE_LBVH_LEAF, k) != RL(0.0)) {
            *prob = p;
            return (uint)TIDE_SOA(t, nc, TIDE_LBVH_CHILD, k);
        }
        uint l = k + 1u, r = (uint)TIDE_SOA(t, nc, TIDE_LBVH_CHILD, k);
        real il = lbvh_importance(t, nc, l, x, n), ir = lbvh_importance(t, nc, r, x, n);
        if (!(il + ir > RL(0.0))) break;
        real pl = il / (il + ir);
        int left = u < pl;
        u = left ? u / pl : (u - pl) / (RL(1.0) - pl);
        u = fmin(u, RL(0.99999994));
        p *= left ? pl : RL(1.0) - pl;
        k = left ? l : r;
    }
    *prob = RL(0.0);
    return TIDE_NO_LIGHT;
}

// Probability that lbvh_pick at (x, n) returns the light whose root-to-leaf choices are
// `trail` (bit d set: right child at depth d).
TIDE_FN real lbvh_pick_probability(TIDE_GLOBAL const float* t, uint nc, uint trail, Vec3 x,
                                   Vec3 n) {
    uint k = 0u;
    real p = RL(1.0);
    for (int depth = 0; depth <= TIDE_LBVH_MAX_DEPTH; ++depth) {
        if (TIDE_SOA(t, nc, TIDE_LBVH_LEAF, k) != RL(0.0)) return p;
        uint l = k + 1u, r = (uint)TIDE_SOA(t, nc, TIDE_LBVH_CHILD, k);
        real il = lbvh_importance(t, nc, l, x, n), ir = lbvh_importance(t, nc, r, x, n);
        if (!(il + ir > RL(0.0))) return RL(0.0);
        int right = (trail >> depth) & 1u;
        p *= right ? ir / (il + ir) : il / (il + ir);
        k = right ? r : l;
    }
    return RL(0.0);
}
#endif
