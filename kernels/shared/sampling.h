// Sampling routines shared by the shade kernels and the C++ tests. Directions are in the local
// shading frame (z = normal) unless the name says otherwise.
#ifndef TIDE_SHARED_SAMPLING_H
#define TIDE_SHARED_SAMPLING_H
#include "vec.h"

// Cosine-weighted hemisphere (Malley's method); pdf = cos(theta) / pi.
TIDE_FN Vec3 sample_cosine_hemisphere(float u1, float u2) {
    float r = fast_sqrt(u1);
    float phi = 2.0f * TIDE_PI * u2;
    float z = fast_sqrt(fmax(0.0f, 1.0f - u1));
    return vec3(r * fast_cos(phi), r * fast_sin(phi), z);
}
TIDE_FN float pdf_cosine_hemisphere(float cos_theta) {
    return fmax(cos_theta, 0.0f) * TIDE_INV_PI;
}

// Uniform hemisphere; pdf = 1 / (2 pi).
TIDE_FN Vec3 sample_uniform_hemisphere(float u1, float u2) {
    float z = u1;
    float r = fast_sqrt(fmax(0.0f, 1.0f - z * z));
    float phi = 2.0f * TIDE_PI * u2;
    return vec3(r * fast_cos(phi), r * fast_sin(phi), z);
}

// Direction in the frame around unit axis `a`: cos_t from a, azimuth phi (sin^2 given for
// accuracy near the axis).
TIDE_FN Vec3 direction_around(Vec3 a, float sin2_t, float cos_t, float phi) {
    float st = fast_sqrt(fmax(0.0f, sin2_t));
    Vec3 l = vec3(st * fast_cos(phi), st * fast_sin(phi), cos_t);
    return frame_to_world(frame_from_normal(a), l);
}

// Uniform point on a triangle: barycentrics (b1, b2) of v1 and v2 (square-root warp).
typedef struct {
    float b1, b2;
} Bary;
TIDE_FN Bary sample_triangle_uniform(float u1, float u2) {
    float s = fast_sqrt(u1);
    Bary b;
    b.b1 = s * (1.0f - u2);
    b.b2 = s * u2;
    return b;
}

// cos(max(0, a - b)) and sin(max(0, a - b)) from the sines and cosines of angles a, b in
// [0, pi]: the cosine bounds of light picking (lights.h, light_bvh.h).
TIDE_FN float cos_sub_clamped(float sa, float ca, float sb, float cb) {
    return ca > cb ? 1.0f : ca * cb + sa * sb;
}
TIDE_FN float sin_sub_clamped(float sa, float ca, float sb, float cb) {
    return ca > cb ? 0.0f : sa * cb - ca * sb;
}

// Power heuristic with beta = 2 (Veach 1997); 0 when pdf_a is 0.
TIDE_FN float power_heuristic(float pdf_a, float pdf_b) {
    float a2 = pdf_a * pdf_a, b2 = pdf_b * pdf_b;
    return a2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}
#endif
