// Vec3: three scalars, not float3. float3 arithmetic becomes vector-typed IR that PoCL's
// work-item loop vectorizer rejects ("instruction return type cannot be vectorized"); a struct
// of scalars is split into registers and the loop over work-items vectorizes (docs/pocl.md).
// Vec3 also carries two unused floats: the x86-64 ABI (PoCL's target) passes and returns
// structs of at most 16 bytes in SSE registers, which clang writes as <2 x float> values, and
// where control flow merges such values the vector phis and selects survive inlining and stop
// the vectorizer just the same. Larger structs go through memory, which SROA splits into
// scalars completely; the padding is never read. Both languages pad, so structs holding Vec3s
// have one layout.
#ifndef TIDE_SHARED_VEC_H
#define TIDE_SHARED_VEC_H
#include "compat.h"

typedef struct {
    real x, y, z;
    real unused_[2];  // see above: > 16 bytes, so never coerced to <2 x float>
} Vec3;

TIDE_FN Vec3 vec3(real x, real y, real z) {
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
TIDE_FN Vec3 v_scale(Vec3 a, real s) {
    return vec3(a.x * s, a.y * s, a.z * s);
}
TIDE_FN Vec3 v_neg(Vec3 a) {
    return vec3(-a.x, -a.y, -a.z);
}
TIDE_FN real v_dot(Vec3 a, Vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
TIDE_FN Vec3 v_cross(Vec3 a, Vec3 b) {
    return vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
TIDE_FN real v_length2(Vec3 a) {
    return v_dot(a, a);
}
TIDE_FN Vec3 v_normalize(Vec3 a) {
    return v_scale(a, fast_rsqrt(v_dot(a, a)));
}
// All components finite: one test of their sum, which is NaN or Inf when any component is
// (or when it overflows, also a bad value). Compares, not is_finite_bits: bit tests of the
// components, or of their sum, get packed into vector-typed IR by the SLP pass, which stops
// PoCL's work-item vectorizer in the shade kernels. The kernels are built without
// -cl-fast-relaxed-math (finite-math-only would fold these compares to true).
TIDE_FN int v_is_finite(Vec3 a) {
    real s = a.x + a.y + a.z;
    return s < TIDE_INF && s > -TIDE_INF;
}
TIDE_FN real v_max_component(Vec3 a) {
    return fmax(a.x, fmax(a.y, a.z));
}
// Per-component select. Never `c ? a : b` on whole Vec3s in kernel code: the x86-64 ABI packs
// small structs, so that becomes a <2 x float> select, and vector-typed IR stops PoCL's
// work-item vectorizer ("instruction return type cannot be vectorized").
// a, made to depend on `prev` (exact for finite prev): LLVM's SLP pass packs independent
// identical computations (two normalizations, say) into <2 x float> operations, which stop
// PoCL's work-item vectorizer; one computation chained to the other's result cannot be packed.
TIDE_FN Vec3 v_chain(Vec3 a, real prev) {
    real z = RL(0.0) * prev;
    return vec3(a.x + z, a.y + z, a.z + z);
}
TIDE_FN Vec3 v_select(int c, Vec3 a, Vec3 b) {
    return vec3(c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z);
}
// Component by runtime index 0..2 (selects, no private-array indexing).
TIDE_FN real v_get(Vec3 a, int k) {
    return k == 0 ? a.x : (k == 1 ? a.y : a.z);
}

// Orthonormal basis around a unit normal: Duff et al. 2017, "Building an Orthonormal Basis,
// Revisited". copysign, not sign(): OpenCL's sign(0) is 0, which would break n.z == 0.
typedef struct {
    Vec3 t, b, n;
} Frame;
// v turned by the inverse of the unit quaternion (x, y, z, w): v + 2 w (q x v) + 2 q x (q x v)
// with q = -(x, y, z).
TIDE_FN Vec3 quat_rotate_inverse(real x, real y, real z, real w, Vec3 v) {
    Vec3 q = vec3(-x, -y, -z);
    Vec3 t = v_scale(v_cross(q, v), RL(2.0));
    return v_add(v, v_add(v_scale(t, w), v_cross(q, t)));
}

TIDE_FN Frame frame_from_normal(Vec3 n) {
    real s = copysign(RL(1.0), n.z);
    real a = -RL(1.0) / (s + n.z);
    real b = n.x * n.y * a;
    Frame f;
    f.t = vec3(RL(1.0) + s * n.x * n.x * a, s * b, -s * n.x);
    f.b = vec3(b, s + n.y * n.y * a, -n.y);
    f.n = n;
    return f;
}
// A frame's tangent from a surface derivative: dp/du without its n component, normalized
// (Mitsuba's shading frame; the base frame of normal and bump maps, perturb.h); where that has no
// direction, the tangent of frame_from_normal(n).
TIDE_FN Vec3 base_tangent(Vec3 n, Vec3 dpdu) {
    Vec3 s = v_sub(dpdu, v_scale(n, v_dot(n, dpdu)));
    real len2 = v_length2(s);
    int ok = len2 > RL(1e-30) && is_finite_bits(len2);
    return v_select(ok, v_scale(s, fast_rsqrt(ok ? len2 : RL(1.0))), frame_from_normal(n).t);
}
TIDE_FN Vec3 frame_to_world(Frame f, Vec3 v) {
    return v_add(v_add(v_scale(f.t, v.x), v_scale(f.b, v.y)), v_scale(f.n, v.z));
}
TIDE_FN Vec3 frame_to_local(Frame f, Vec3 v) {
    return vec3(v_dot(v, f.t), v_dot(v, f.b), v_dot(v, f.n));
}
#endif
