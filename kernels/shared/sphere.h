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
TIDE_FN float sphere_intersect(Vec3 c, float r, Vec3 o, Vec3 d, float tmax) {
    Vec3 f = v_sub(o, c);
    float a = v_dot(d, d);
    float b = -v_dot(f, d);
    Vec3 l = v_add(f, v_scale(d, b / a));
    float disc = a * (r * r - v_length2(l));
    float cc = v_length2(f) - r * r;
    float q = b + copysign(sqrt(fmax(disc, 0.0f)), b);
    float t0 = cc / q, t1 = q / a;
    float tn = fmin(t0, t1), tf = fmax(t0, t1);
    float t = tn > 0.0f ? tn : tf;
    return disc >= 0.0f && t > 0.0f && t < tmax ? t : -1.0f;
}

// The hit point projected onto the sphere (removing the error of o + t d).
TIDE_FN Vec3 sphere_point(Vec3 c, float r, Vec3 p) {
    Vec3 v = v_sub(p, c);
    return v_add(c, v_scale(v, r * fast_rsqrt(fmax(v_length2(v), 1e-37f))));
}

// 1 - cos(theta_max) of the cone a sphere of radius^2 r2 subtends from distance^2 d2 > r2,
// accurate for tiny spheres: sin^2 / (1 + cos) avoids the cancellation in 1 - cos.
TIDE_FN float sphere_cone_one_minus_cos(float r2, float d2) {
    float sin2 = r2 / d2;
    float cos_max = sqrt(fmax(0.0f, 1.0f - sin2));
    return sin2 / (1.0f + cos_max);
}

// Density of a direction uniform in that cone.
TIDE_FN float sphere_cone_pdf(float r2, float d2) {
    return 1.0f / (2.0f * TIDE_PI * sphere_cone_one_minus_cos(r2, d2));
}

// Solid-angle density of sampling the sphere (centre c, radius r) from point x, for a
// direction that meets it: uniform in the cone from outside, uniform by area from inside
// (dist2 and cos_light: the distance^2 to the point met and the cosine there).
TIDE_FN float sphere_pdf(Vec3 c, float r, Vec3 x, float dist2, float cos_light) {
    float d2 = v_length2(v_sub(x, c)), r2 = r * r;
    float cone = sphere_cone_pdf(r2, d2);
    float area = cos_light > 0.0f ? dist2 / (cos_light * 4.0f * TIDE_PI * r2) : 0.0f;
    return d2 > r2 ? cone : area;
}

// A point on the sphere seen from x, with density sphere_pdf(): from outside, the point met by
// a direction uniform in the cone (found from the angle alpha at the centre); from inside, a
// uniform point on the whole sphere. Returns the point's outward unit normal.
TIDE_FN Vec3 sphere_sample_normal(Vec3 c, float r, Vec3 x, float u1, float u2) {
    Vec3 to_x = v_sub(x, c);
    float d2 = v_length2(to_x), r2 = r * r;
    float sin2_max = r2 / d2;
    float one_minus_cos_max = sphere_cone_one_minus_cos(r2, d2);
    float one_minus_cos_t = u1 * one_minus_cos_max;
    float cos_t = 1.0f - one_minus_cos_t;
    float sin2_t = one_minus_cos_t * (2.0f - one_minus_cos_t);
    float sin_max = sqrt(sin2_max);
    float cos_alpha = sin2_t / sin_max + cos_t * sqrt(fmax(0.0f, 1.0f - sin2_t / sin2_max));
    float sin2_alpha = fmax(0.0f, 1.0f - cos_alpha * cos_alpha);
    // Inside: uniform over the sphere, around z. One direction_around with selected inputs (two
    // calls get packed into <2 x float> by LLVM's SLP pass, which stops PoCL's vectorizer).
    int outside = d2 > r2;
    float z = 1.0f - 2.0f * u1;
    Vec3 axis = v_select(outside, v_scale(to_x, fast_rsqrt(d2)), vec3(0.0f, 0.0f, 1.0f));
    return direction_around(axis, outside ? sin2_alpha : 1.0f - z * z, outside ? cos_alpha : z,
                            2.0f * TIDE_PI * u2);
}

// Mitsuba's sphere parameterization: u = phi / 2 pi, v = theta / pi about +z.
TIDE_FN float sphere_u(Vec3 n) {
    float phi = atan2(n.y, n.x);
    return (phi < 0.0f ? phi + 2.0f * TIDE_PI : phi) * (0.5f * TIDE_INV_PI);
}
TIDE_FN float sphere_v(Vec3 n) {
    return acos(fmin(1.0f, fmax(-1.0f, n.z))) * TIDE_INV_PI;
}
#endif
