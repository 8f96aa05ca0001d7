// Vec3: three scalars, not float3. float3 arithmetic becomes vector-typed IR that PoCL's
// work-item loop vectorizer rejects ("instruction return type cannot be vectorized"); a struct of
// scalars is split into registers and the loop over work-items vectorizes (POCL_NOTES.md).
#ifndef TIDE_SHARED_VEC_H
#define TIDE_SHARED_VEC_H
#include "compat.h"

typedef struct {
    float x, y, z;
} Vec3;

TIDE_FN Vec3 vec3(float x, float y, float z) {
    Vec3 r;
    r.x = x;
    r.y = y;
    r.z = z;
    return r;
}
TIDE_FN Vec3 v_add(Vec3 a, Vec3 b) {
    return vec3(a.x + b.x, a.y + b.y, a.z + b.z);
}
TIDE_FN Vec3 v_sub(Vec3 a, Vec3 b) {
    return vec3(a.x - b.x, a.y - b.y, a.z - b.z);
}
TIDE_FN Vec3 v_mul(Vec3 a, Vec3 b) {
    return vec3(a.x * b.x, a.y * b.y, a.z * b.z);
}
TIDE_FN Vec3 v_scale(Vec3 a, float s) {
    return vec3(a.x * s, a.y * s, a.z * s);
}
TIDE_FN Vec3 v_neg(Vec3 a) {
    return vec3(-a.x, -a.y, -a.z);
}
TIDE_FN float v_dot(Vec3 a, Vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
TIDE_FN Vec3 v_cross(Vec3 a, Vec3 b) {
    return vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
TIDE_FN float v_length2(Vec3 a) {
    return v_dot(a, a);
}
TIDE_FN Vec3 v_normalize(Vec3 a) {
    return v_scale(a, fast_rsqrt(v_dot(a, a)));
}
TIDE_FN float v_max_component(Vec3 a) {
    return fmax(a.x, fmax(a.y, a.z));
}
// Component by runtime index 0..2 (selects, no private-array indexing).
TIDE_FN float v_get(Vec3 a, int k) {
    return k == 0 ? a.x : (k == 1 ? a.y : a.z);
}

// Orthonormal basis around a unit normal: Duff et al. 2017, "Building an Orthonormal Basis,
// Revisited". copysign, not sign(): OpenCL's sign(0) is 0, which would break n.z == 0.
typedef struct {
    Vec3 t, b, n;
} Frame;
TIDE_FN Frame frame_from_normal(Vec3 n) {
    float s = copysign(1.0f, n.z);
    float a = -1.0f / (s + n.z);
    float b = n.x * n.y * a;
    Frame f;
    f.t = vec3(1.0f + s * n.x * n.x * a, s * b, -s * n.x);
    f.b = vec3(b, s + n.y * n.y * a, -n.y);
    f.n = n;
    return f;
}
TIDE_FN Vec3 frame_to_world(Frame f, Vec3 v) {
    return v_add(v_add(v_scale(f.t, v.x), v_scale(f.b, v.y)), v_scale(f.n, v.z));
}
TIDE_FN Vec3 frame_to_local(Frame f, Vec3 v) {
    return vec3(v_dot(v, f.t), v_dot(v, f.b), v_dot(v, f.n));
}
#endif
