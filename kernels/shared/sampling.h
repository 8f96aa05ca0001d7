// Sampling routines shared by the shade kernels and the C++ tests. Directions are in the local
// shading frame (z = normal) unless the name says otherwise.
#ifndef TIDE_SHARED_SAMPLING_H
#define TIDE_SHARED_SAMPLING_H
#include "vec.h"

// Cosine-weighted hemisphere (Malley's method); pdf = cos(theta) / pi.
TIDE_FN Vec3 sample_cosine_hemisphere(real u1, real u2) {
    real r = fast_sqrt(u1);
    real phi = RL(2.0) * TIDE_PI * u2;
    real z = fast_sqrt(fmax(RL(0.0), RL(1.0) - u1));
    return vec3(r * fast_cos(phi), r * fast_sin(phi), z);
}

// Uniform hemisphere; pdf = 1 / (2 pi).
TIDE_FN Vec3 sample_uniform_hemisphere(real u1, real u2) {
    real z = u1;
    real r = fast_sqrt(fmax(RL(0.0), RL(1.0) - z * z));
    real phi = RL(2.0) * TIDE_PI * u2;
    return vec3(r * fast_cos(phi), r * fast_sin(phi), z);
}

// Direction in the frame around unit axis `a`: cos_t from a, azimuth phi (sin^2 given for
// accuracy near the axis).
TIDE_FN Vec3 direction_around(Vec3 a, real sin2_t, real cos_t, real phi) {
    real st = fast_sqrt(fmax(RL(0.0), sin2_t));
    Vec3 l = vec3(st * fast_cos(phi), st * fast_sin(phi), cos_t);
    return frame_to_world(frame_from_normal(a), l);
}

// Uniform point on a triangle: barycentrics (b1, b2) of v1 and v2 (square-root warp).
typedef struct {
    real b1, b2;
} Bary;
TIDE_FN Bary sample_triangle_uniform(real u1, real u2) {
    real s = fast_sqrt(u1);
    Bary b;
    b.b1 = s * (RL(1.0) - u2);
    b.b2 = s * u2;
    return b;
}

// cos(max(0, a - b)) and sin(max(0, a - b)) from the sines and cosines of angles a, b in
// [0, pi]: the cosine bounds of light picking (lights.h, light_bvh.h).
TIDE_FN real cos_sub_clamped(real sa, real ca, real sb, real cb) {
    return ca > cb ? RL(1.0) : ca * cb + sa * sb;
}
TIDE_FN real sin_sub_clamped(real sa, real ca, real sb, real cb) {
    return ca > cb ? RL(0.0) : sa * cb - ca * sb;
}

// Power heuristic with beta = 2 (Veach 1997); 0 when pdf_a is 0.
TIDE_FN real power_heuristic(real pdf_a, real pdf_b) {
    real a2 = pdf_a * pdf_a, b2 = pdf_b * pdf_b;
    return a2 > RL(0.0) ? a2 / (a2 + b2) : RL(0.0);
}
#endif
