// Analytic spheres: the ray-sphere test, the hit point and normal, and sampling by solid angle
// (as pbrt-v4's Sphere::Sample). Spheres live in Triangle records (scene_types.h).
#ifndef TIDE_SHARED_SPHERE_H
#define TIDE_SHARED_SPHERE_H
#include "geometry.h"
#include "sampling.h"

TIDE_FN Vec3 sphere_center(Triangle rec) {
    return vec3(rec.v0x, rec.v0y, rec.v0z);
}

// Nearest t in (0, tmax) where o + t d meets the sphere, or -1. The discriminant is formed
// from the distance of the centre to the ray's line (Haines et al., "Precision Improvements
// for Ray/Sphere Intersection", Ray Tracing Gems ch. 7), so it stays accurate for small
// spheres far away; the roots come from the numerically stable pair c / q, q / a.
TIDE_FN real sphere_intersect(Vec3 c, real r, Vec3 o, Vec3 d, real tmax) {
    Vec3 f = v_sub(o, c);
    real a = v_dot(d, d);
    real b = -v_dot(f, d);
    Vec3 l = v_add(f, v_scale(d, b / a));
    real disc = a * (r * r - v_length2(l));
    real cc = v_length2(f) - r * r;
    real q = b + copysign(sqrt(fmax(disc, RL(0.0))), b);
    real t0 = cc / q, t1 = q / a;
    real tn = fmin(t0, t1), tf = fmax(t0, t1);
    real t = tn > RL(0.0) ? tn : tf;
    return disc >= RL(0.0) && t > RL(0.0) && t < tmax ? t : -RL(1.0);
}

// The hit point projected onto the sphere (removing the error of o + t d).
TIDE_FN Vec3 sphere_point(Vec3 c, real r, Vec3 p) {
    Vec3 v = v_sub(p, c);
    return v_add(c, v_scale(v, r * fast_rsqrt(fmax(v_length2(v), RL(1e-37)))));
}

// 1 - cos(theta_max) of the cone a sphere of radius^2 r2 subtends from distance^2 d2 > r2,
// accurate for tiny spheres: sin^2 / (1 + cos) avoids the cancellation in 1 - cos.
TIDE_FN real sphere_cone_one_minus_cos(real r2, real d2) {
    real sin2 = r2 / d2;
    real cos_max = sqrt(fmax(RL(0.0), RL(1.0) - sin2));
    return sin2 / (RL(1.0) + cos_max);
}

// Density of a direction uniform in that cone.
TIDE_FN real sphere_cone_pdf(real r2, real d2) {
    return RL(1.0) / (RL(2.0) * TIDE_PI * sphere_cone_one_minus_cos(r2, d2));
}

// Solid-angle density of sampling the sphere (centre c, radius r) from point x, for a
// direction that meets it: uniform in the cone from outside, uniform by area from inside
// (dist2 and cos_light: the distance^2 to the point met and the cosine there).
TIDE_FN real sphere_pdf(Vec3 c, real r, Vec3 x, real dist2, real cos_light) {
    real d2 = v_length2(v_sub(x, c)), r2 = r * r;
    real cone = sphere_cone_pdf(r2, d2);
    real area = cos_light > RL(0.0) ? dist2 / (cos_light * RL(4.0) * TIDE_PI * r2) : RL(0.0);
    return d2 > r2 ? cone : area;
}

// A point on the sphere seen from x, with density sphere_pdf(): from outside, the point met by
// a direction uniform in the cone (found from the angle alpha at the centre); from inside, a
// uniform point on the whole sphere. Returns the point's outward unit normal.
TIDE_FN Vec3 sphere_sample_normal(Vec3 c, real r, Vec3 x, real u1, real u2) {
    Vec3 to_x = v_sub(x, c);
    real d2 = v_length2(to_x), r2 = r * r;
    real sin2_max = r2 / d2;
    real one_minus_cos_max = sphere_cone_one_minus_cos(r2, d2);
    real one_minus_cos_t = u1 * one_minus_cos_max;
    real cos_t = RL(1.0) - one_minus_cos_t;
    real sin2_t = one_minus_cos_t * (RL(2.0) - one_minus_cos_t);
    real sin_max = sqrt(sin2_max);
    real cos_alpha = sin2_t / sin_max + cos_t * sqrt(fmax(RL(0.0), RL(1.0) - sin2_t / sin2_max));
    real sin2_alpha = fmax(RL(0.0), RL(1.0) - cos_alpha * cos_alpha);
    // Inside: uniform over the sphere, around z. One direction_around with selected inputs (two
    // calls get packed into <2 x float> by LLVM's SLP pass, which stops PoCL's vectorizer).
    int outside = d2 > r2;
    real z = RL(1.0) - RL(2.0) * u1;
    Vec3 axis = v_select(outside, v_scale(to_x, fast_rsqrt(d2)), vec3(RL(0.0), RL(0.0), RL(1.0)));
    return direction_around(axis, outside ? sin2_alpha : RL(1.0) - z * z, outside ? cos_alpha : z,
                            RL(2.0) * TIDE_PI * u2);
}

// Mitsuba's sphere parameterization: u = phi / 2 pi, v = theta / pi about +z.
TIDE_FN real sphere_u(Vec3 n) {
    real phi = atan2(n.y, n.x);
    return (phi < RL(0.0) ? phi + RL(2.0) * TIDE_PI : phi) * (RL(0.5) * TIDE_INV_PI);
}
TIDE_FN real sphere_v(Vec3 n) {
    return acos(fmin(RL(1.0), fmax(-RL(1.0), n.z))) * TIDE_INV_PI;
}

// Mitsuba's surface derivatives of a sphere of radius r at l, the unit direction of the point
// in the sphere's own frame: dp/du = 2 pi r (-l.y, l.x, 0), dp/dv = pi r (l.z cos phi, l.z sin
// phi, -sin theta), and dp/dv = pi r (1, 0, 0) at the poles. Both in that frame.
TIDE_FN void sphere_dp_duv(Vec3 l, real r, Vec3* dpdu, Vec3* dpdv) {
    real rd = sqrt(l.x * l.x + l.y * l.y);
    int pole = rd == RL(0.0);
    real inv = pole ? RL(0.0) : RL(1.0) / rd;
    *dpdu = v_scale(vec3(-l.y, l.x, RL(0.0)), RL(2.0) * TIDE_PI * r);
    Vec3 v = v_select(pole, vec3(RL(1.0), RL(0.0), RL(0.0)),
                      vec3(l.z * l.x * inv, l.z * l.y * inv, -rd));
    *dpdv = v_scale(v, TIDE_PI * r);
}
#endif
