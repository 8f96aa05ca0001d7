// Triangles and rays: the device triangle layout, the watertight ray-triangle test and the
// ray-origin offset. Shared by the extend/connect kernels, the shade kernels and the C++ tests.
#ifndef TIDE_SHARED_GEOMETRY_H
#define TIDE_SHARED_GEOMETRY_H
#include "vec.h"

// One triangle in BVH leaf order: its three vertices (36 bytes, no padding).
typedef struct {
    float v0x, v0y, v0z;
    float v1x, v1y, v1z;
    float v2x, v2y, v2z;
} Triangle;

// Field by field: a whole-struct copy from global memory becomes an aggregate load that stops
// PoCL's work-item loop vectorizer ("instruction return type cannot be vectorized").
TIDE_FN Triangle load_triangle(TIDE_GLOBAL const Triangle* tris, uint i) {
    Triangle t;
    t.v0x = tris[i].v0x;
    t.v0y = tris[i].v0y;
    t.v0z = tris[i].v0z;
    t.v1x = tris[i].v1x;
    t.v1y = tris[i].v1y;
    t.v1z = tris[i].v1z;
    t.v2x = tris[i].v2x;
    t.v2y = tris[i].v2y;
    t.v2z = tris[i].v2z;
    return t;
}

TIDE_FN Vec3 tri_v0(Triangle t) {
    return vec3(t.v0x, t.v0y, t.v0z);
}
TIDE_FN Vec3 tri_v1(Triangle t) {
    return vec3(t.v1x, t.v1y, t.v1z);
}
TIDE_FN Vec3 tri_v2(Triangle t) {
    return vec3(t.v2x, t.v2y, t.v2z);
}
// Unnormalized geometric normal; its direction follows the winding (v0, v1, v2).
TIDE_FN Vec3 tri_normal(Triangle t) {
    return v_cross(v_sub(tri_v1(t), tri_v0(t)), v_sub(tri_v2(t), tri_v0(t)));
}
// Point from barycentrics (b1 weights v1, b2 weights v2): more precise than o + t d.
// The surface derivatives dp/du and dp/dv of a triangle with texture coordinates (u_k, v_k) at
// its corners, as Mitsuba's meshes: e1 = v1 - v0, e2 = v2 - v0 solved against the uv edges;
// where the uvs span no area, the barycentric parameterization (dp/du = e1, dp/dv = e2).
TIDE_FN void tri_dp_duv(Triangle t, real u0, real v0, real u1, real v1, real u2, real v2,
                        Vec3* dpdu, Vec3* dpdv) {
    Vec3 e1 = v_sub(tri_v1(t), tri_v0(t)), e2 = v_sub(tri_v2(t), tri_v0(t));
    real du0 = u1 - u0, dv0 = v1 - v0, du1 = u2 - u0, dv1 = v2 - v0;
    real det = du0 * dv1 - dv0 * du1;
    int flat = det == RL(0.0);
    du0 = flat ? RL(1.0) : du0;
    dv0 = flat ? RL(0.0) : dv0;
    du1 = flat ? RL(0.0) : du1;
    dv1 = flat ? RL(1.0) : dv1;
    real inv = RL(1.0) / (flat ? RL(1.0) : det);
    *dpdu = v_scale(v_sub(v_scale(e1, dv1), v_scale(e2, dv0)), inv);
    *dpdv = v_scale(v_sub(v_scale(e2, du0), v_scale(e1, du1)), inv);
}

TIDE_FN Vec3 tri_point(Triangle t, real b1, real b2) {
    Vec3 p = v_scale(tri_v0(t), RL(1.0) - b1 - b2);
    return v_add(p, v_add(v_scale(tri_v1(t), b1), v_scale(tri_v2(t), b2)));
}

// Per-ray constants of the watertight test: Woop, Benthin and Wald 2013, "Watertight
// Ray/Triangle Intersection". The ray is sheared so that it runs along +z of a permuted space.
typedef struct {
    Vec3 org;
    int kx, ky, kz;
    real sx, sy, sz;
} WatertightRay;

TIDE_FN WatertightRay watertight_setup(Vec3 org, Vec3 dir) {
    WatertightRay r;
    r.org = org;
    real ax = fabs(dir.x), ay = fabs(dir.y), az = fabs(dir.z);
    r.kz = (ax > ay) ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    r.kx = r.kz == 2 ? 0 : r.kz + 1;
    r.ky = r.kx == 2 ? 0 : r.kx + 1;
    real dz = v_get(dir, r.kz);
    if (dz < RL(0.0)) {  // keep the winding of the permuted space
        int k = r.kx;
        r.kx = r.ky;
        r.ky = k;
    }
    r.sx = v_get(dir, r.kx) / dz;
    r.sy = v_get(dir, r.ky) / dz;
    r.sz = RL(1.0) / dz;
    return r;
}

// Hit with t in (0, tmax): returns t and the barycentrics of v1 and v2, or t < 0 for a miss.
// Edges shared by two triangles are hit by exactly one or both, never by neither; degenerate
// triangles (det == 0) are never hit.
typedef struct {
    real t, b1, b2;
} TriHit;

TIDE_FN TriHit watertight_intersect(WatertightRay r, Triangle tri, real tmax) {
    // No fused multiply-add: an edge shared by two triangles must get exactly opposite edge
    // functions in both, and fma(a, b, -c d) is not the negation of fma(c, d, -a b).
    TIDE_NO_CONTRACT
    TriHit h;
    h.t = -RL(1.0);
    h.b1 = RL(0.0);
    h.b2 = RL(0.0);
    Vec3 a = v_sub(tri_v0(tri), r.org), b = v_sub(tri_v1(tri), r.org),
         c = v_sub(tri_v2(tri), r.org);
    real az = v_get(a, r.kz), bz = v_get(b, r.kz), cz = v_get(c, r.kz);
    real ax = v_get(a, r.kx) - r.sx * az, ay = v_get(a, r.ky) - r.sy * az;
    real bx = v_get(b, r.kx) - r.sx * bz, by = v_get(b, r.ky) - r.sy * bz;
    real cx = v_get(c, r.kx) - r.sx * cz, cy = v_get(c, r.ky) - r.sy * cz;
    real u = cx * by - cy * bx;
    real v = ax * cy - ay * cx;
    real w = bx * ay - by * ax;
    if ((u < RL(0.0) || v < RL(0.0) || w < RL(0.0)) && (u > RL(0.0) || v > RL(0.0) || w > RL(0.0)))
        return h;
    real det = u + v + w;
    if (det == RL(0.0)) return h;
    real tt = u * (r.sz * az) + v * (r.sz * bz) + w * (r.sz * cz);
    real sdet = copysign(RL(1.0), det);
    if (tt * sdet <= RL(0.0) || tt * sdet > tmax * fabs(det)) return h;
    real inv = RL(1.0) / det;
    h.t = tt * inv;
    h.b1 = v * inv;
    h.b2 = w * inv;
    return h;
}

// Ray origin offset along the geometric normal by an integer number of ULPs of real, so that
// the offset scales with the coordinates' magnitude: Waechter and Binder, "A Fast and Robust
// Method for Avoiding Self-Intersection", Ray Tracing Gems ch. 6. n points to the side the ray
// leaves on. Near the origin the offset is absolute: 2^-16 in float; in double the same 2^7
// epsilons (2^-45), as the hit point's rounding error shrinks by the same 2^-29.
#ifdef TIDE_DOUBLE
#define TIDE_OFFSET_ABS RL(2.8421709430404007e-14)  // 2^-45
#else
#define TIDE_OFFSET_ABS (RL(1.0) / RL(65536.0))
#endif
TIDE_FN real offset_component(real p, real n) {
    const real origin = RL(1.0) / RL(32.0), float_scale = TIDE_OFFSET_ABS, int_scale = RL(256.0);
    real_int of_i = (real_int)(int_scale * n);
    real p_i = real_of_int_bits(int_bits_of_real(p) + (p < RL(0.0) ? -of_i : of_i));
    // Two compares rather than fabs(p) < origin: PoCL implements fabs as a bit mask, which its
    // SLP pass packs into <2 x i32> across components, stopping the work-item vectorizer.
    return (p < origin && p > -origin) ? p + float_scale * n : p_i;
}
// The components are chained through `+ 0.0f * x` (exact for finite x, up to the sign of a zero
// coordinate, which takes the |p| < origin branch either way): independent, they are packed
// into <2 x float> by LLVM's SLP pass, and PoCL then leaves the shade loop scalar (measured on
// the Veach scene's shade kernels).
TIDE_FN Vec3 offset_ray_origin(Vec3 p, Vec3 n) {
    real x = offset_component(p.x, n.x);
    real y = offset_component(p.y + RL(0.0) * x, n.y);
    real z = offset_component(p.z + RL(0.0) * y, n.z);
    return vec3(x, y, z);
}
#endif
