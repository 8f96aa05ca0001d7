// Lights: picking one, sampling a point or direction on it for next-event estimation, and the
// density of reaching it by BRDF sampling (for MIS). Rows of the light table have a kind
// (scene_types.h); the host sets TIDE_LIGHT_KINDS, the bit mask of the kinds in the scene, so
// a scene with one kind compiles to straight-line code for it.
#ifndef TIDE_SHARED_LIGHTS_H
#define TIDE_SHARED_LIGHTS_H
#include "scene_types.h"
#include "sphere.h"
#include "texture.h"

#ifndef TIDE_LIGHT_KINDS
#define TIDE_LIGHT_KINDS TIDE_LIGHT_KINDS_ALL
#endif
// Whether a row of kind `kind` is of kind K; constant-folded when the scene has one kind.
#define TIDE_LIGHT_IS(kind, K) \
    (((TIDE_LIGHT_KINDS >> (K)) & 1u) != 0u && (TIDE_LIGHT_KINDS == (1u << (K)) || (kind) == (K)))

// Index k of the first cdf entry greater than u: a branch-free binary search whose trip count,
// TIDE_LIGHT_POW2 (a power of two >= count, set by the host from the scene), is a compile-time
// constant, so the loop unrolls and the work-item loop around it still vectorizes.
#ifndef TIDE_LIGHT_POW2
#define TIDE_LIGHT_POW2 1u
#endif
TIDE_FN uint light_pick(TIDE_GLOBAL const float* cdf, uint count, float u) {
    uint k = 0;
#ifdef __OPENCL_C_VERSION__
#pragma unroll
#endif
    for (uint step = TIDE_LIGHT_POW2; step > 0; step >>= 1) {
        if (k + step <= count && cdf[k + step - 1] <= u) k += step;
    }
    return k < count ? k : (count > 0u ? count - 1u : 0u);  // no lights: row 0, never used
}

TIDE_FN uint light_kind(TIDE_GLOBAL const float* table, uint count, uint li) {
    return (uint)TIDE_SOA(table, count, TIDE_LIGHT_KIND, li);
}

// Uniform direction on the sphere, the environment's sampling density 1 / 4 pi.
TIDE_FN Vec3 sample_uniform_sphere(float u1, float u2) {
    float z = 1.0f - 2.0f * u1;
    return direction_around(vec3(0.0f, 0.0f, 1.0f), 1.0f - z * z, z, 2.0f * TIDE_PI * u2);
}

// Radiance of the environment (row info.env_light) along world direction d.
TIDE_FN Vec3 env_radiance(TIDE_GLOBAL const float* table, LightInfo info, TIDE_TEX_PARAMS, Vec3 d) {
    Vec3 le = soa_vec3(table, info.count, TIDE_LIGHT_EMIT, info.env_light);
#ifdef TIDE_ENV_MAP
    le = v_mul(le, env_map_eval(TIDE_TEX_ARGS, info, d));
#endif
    return le;
}

typedef struct {
    Vec3 wi;      // unit direction from the shading point to the light
    Vec3 target;  // end of the shadow ray
    Vec3 le;      // radiance arriving along wi (point lights: intensity / distance^2)
    float pdf;    // solid-angle density of wi, pick probability included; delta: the pick
    int delta;    // a point light: not reachable by BRDF sampling, so no MIS
    int valid;    // the light can illuminate the shading point along wi
} LightSample;

// Next-event sample of light li from p: the shading point offset to the side it leaves on,
// so an emitting sphere through the shading point knows which side it is seen from.
TIDE_FN LightSample light_sample(TIDE_GLOBAL const float* table, LightInfo info, TIDE_TEX_PARAMS,
                                 uint li, Vec3 p, float u1, float u2) {
    uint lc = info.count;
    uint kind = light_kind(table, lc, li);
    float pick = TIDE_SOA(table, lc, TIDE_LIGHT_PICK, li);
    Vec3 lp = soa_vec3(table, lc, TIDE_LIGHT_P, li);
    LightSample s;
    s.le = soa_vec3(table, lc, TIDE_LIGHT_EMIT, li);
    s.delta = 0;
    // Area lights: a point y with emitting normal ny and density pdf_area per unit area.
    Vec3 y = lp, ny = vec3(0.0f, 0.0f, 1.0f);
    float pdf_area = 0.0f;
    int area_light = 0;
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_TRIANGLE)) {
        Bary b = sample_triangle_uniform(u1, u2);
        y = v_add(lp, v_add(v_scale(soa_vec3(table, lc, TIDE_LIGHT_E1, li), b.b1),
                            v_scale(soa_vec3(table, lc, TIDE_LIGHT_E2, li), b.b2)));
        ny = soa_vec3(table, lc, TIDE_LIGHT_N, li);
        pdf_area = TIDE_SOA(table, lc, TIDE_LIGHT_INV_AREA, li);
        area_light = 1;
    }
    float cone_pdf = 0.0f;
    int cone = 0;
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_SPHERE)) {
        float r = TIDE_SOA(table, lc, TIDE_LIGHT_E1, li);
        float sign = TIDE_SOA(table, lc, TIDE_LIGHT_E1 + 1u, li);
        Vec3 n = sphere_sample_normal(lp, r, p, u1, u2);
        y = v_add(lp, v_scale(n, r));
        ny = v_scale(n, sign);
        float d2 = v_length2(v_sub(p, lp));
        cone = d2 > r * r;
        cone_pdf = 1.0f / (2.0f * TIDE_PI * sphere_cone_one_minus_cos(r * r, d2));
        pdf_area = TIDE_SOA(table, lc, TIDE_LIGHT_INV_AREA, li);
        area_light = 1;
    }
    Vec3 d = v_sub(y, p);
    float dist2 = v_length2(d);
    Vec3 wi = v_scale(d, fast_rsqrt(dist2));
    float cos_l = -v_dot(ny, wi);
    s.wi = wi;
    s.target = offset_ray_origin(y, ny);
    s.pdf = pick * (cone ? cone_pdf : (cos_l > 0.0f ? pdf_area * dist2 / cos_l : 0.0f));
    s.valid = area_light && cos_l > 0.0f && dist2 > 0.0f;
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_POINT)) {
        s.target = lp;
        s.le = v_scale(s.le, 1.0f / dist2);
        s.pdf = pick;
        s.delta = 1;
        s.valid = dist2 > 0.0f;
    }
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_ENV)) {
        s.wi = sample_uniform_sphere(u1, u2);
        s.target = v_add(p, v_scale(s.wi, info.scene_diameter));
        s.le = env_radiance(table, info, TIDE_TEX_ARGS, s.wi);
        s.pdf = pick * (0.25f * TIDE_INV_PI);
        s.valid = 1;
    }
    return s;
}

// Solid-angle density with which next-event estimation from x reaches the point of light li at
// distance^2 dist2 and cosine cos_light (area lights; pick probability included).
TIDE_FN float light_pdf_hit(TIDE_GLOBAL const float* table, uint lc, uint li, Vec3 x, float dist2,
                            float cos_light) {
    uint kind = light_kind(table, lc, li);
    float pick = TIDE_SOA(table, lc, TIDE_LIGHT_PICK, li);
    float inv_area = TIDE_SOA(table, lc, TIDE_LIGHT_INV_AREA, li);
    float pdf = cos_light > 0.0f ? inv_area * dist2 / cos_light : 0.0f;
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_SPHERE)) {
        Vec3 c = soa_vec3(table, lc, TIDE_LIGHT_P, li);
        float r = TIDE_SOA(table, lc, TIDE_LIGHT_E1, li);
        pdf = sphere_pdf(c, r, x, dist2, cos_light);
    }
    return pick * pdf;
}

// Density with which next-event estimation picks direction d of the environment.
TIDE_FN float env_pdf(TIDE_GLOBAL const float* table, LightInfo info) {
    return TIDE_SOA(table, info.count, TIDE_LIGHT_PICK, info.env_light) * (0.25f * TIDE_INV_PI);
}
#endif
