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

// Index k of the first entry greater than u of a cdf of `count` entries: a branch-free binary
// search in pow2 steps (a power of two >= count, a compile-time constant after inlining), so
// the loop unrolls and the work-item loop around it still vectorizes. Lights: TIDE_LIGHT_POW2;
// environment map rows and columns: TIDE_ENV_POW2 (both set by the host from the scene).
#ifndef TIDE_LIGHT_POW2
#define TIDE_LIGHT_POW2 1u
#endif
#ifndef TIDE_ENV_POW2
#define TIDE_ENV_POW2 (1u << 31)
#endif
TIDE_FN uint cdf_find(TIDE_GLOBAL const float* cdf, uint count, real u, uint pow2) {
    uint k = 0;
#ifdef __OPENCL_C_VERSION__
#pragma unroll
#endif
    for (uint step = pow2; step > 0; step >>= 1) {
        if (k + step <= count && cdf[k + step - 1] <= u) k += step;
    }
    return k < count ? k : (count > 0u ? count - 1u : 0u);  // empty: entry 0, never used
}
TIDE_FN uint light_pick(TIDE_GLOBAL const float* cdf, uint count, real u) {
    return cdf_find(cdf, count, u, TIDE_LIGHT_POW2);
}

// A float, compared as one: integer compares of one value against several kinds are turned
// into a switch by LLVM, which PoCL's vectorizer rejects ("loop contains a switch statement",
// measured with point and environment lights together).
TIDE_FN real light_kind(TIDE_GLOBAL const float* table, uint count, uint li) {
    return TIDE_SOA(table, count, TIDE_LIGHT_KIND, li);
}

// Uniform direction on the sphere, the environment's sampling density 1 / 4 pi.
TIDE_FN Vec3 sample_uniform_sphere(real u1, real u2) {
    real z = RL(1.0) - RL(2.0) * u1;
    return direction_around(vec3(RL(0.0), RL(0.0), RL(1.0)), RL(1.0) - z * z, z,
                            RL(2.0) * TIDE_PI * u2);
}

// Radiance of the environment (row info.env_light) along world direction d.
TIDE_FN Vec3 env_radiance(TIDE_GLOBAL const float* table, LightInfo info, TIDE_TEX_PARAMS, Vec3 d) {
    Vec3 le = soa_vec3(table, info.count, TIDE_LIGHT_EMIT, info.env_light);
#ifdef TIDE_ENV_MAP
    le = v_mul(le, env_map_eval(TIDE_TEX_ARGS, info, d));
#endif
    return le;
}

// Importance sampling of the environment map (TIDE_ENV_MAP) by a piecewise-constant density
// over its texels, proportional to luminance x sin(theta) (built on the host, made positive
// wherever bilinear filtering can give light). env_dist holds the marginal cdf over the h rows,
// then h conditional cdfs over the w columns, then the h x w texel probabilities.
// u rescaled to [0, 1) within the cdf step k it fell in.
TIDE_FN real cdf_remap(TIDE_GLOBAL const float* cdf, uint k, real u) {
    real c0 = k > 0u ? cdf[k - 1u] : RL(0.0), c1 = cdf[k];
    return c1 > c0 ? fmin(fmax((u - c0) / (c1 - c0), RL(0.0)), RL(0.99999994)) : RL(0.5);
}
TIDE_FN real env_map_pdf(TIDE_TEX_PARAMS, LightInfo li, Vec3 d) {
    uint n = tex_count, id = (uint)li.env_tex;
    uint w = TIDE_SOA(tex_info, n, TIDE_TEXI_WIDTH, id),
         h = TIDE_SOA(tex_info, n, TIDE_TEXI_HEIGHT, id);
    real u = env_u(li, d), v = env_v(li, d);
    uint col = (uint)(u * (real)w), row = (uint)(v * (real)h);
    col = col < w ? col : w - 1u;
    row = row < h ? row : h - 1u;
    real pmf = env_dist[h + w * h + row * w + col];
    real st = fast_sin(v * TIDE_PI);  // a precise sin is a call: the kernel stays scalar
    return st > RL(0.0) ? pmf * (real)(w * h) / (RL(2.0) * TIDE_PI * TIDE_PI * st) : RL(0.0);
}
TIDE_FN Vec3 env_map_sample(TIDE_TEX_PARAMS, LightInfo li, real u1, real u2, real* pdf) {
    uint n = tex_count, id = (uint)li.env_tex;
    uint w = TIDE_SOA(tex_info, n, TIDE_TEXI_WIDTH, id),
         h = TIDE_SOA(tex_info, n, TIDE_TEXI_HEIGHT, id);
    uint row = cdf_find(env_dist, h, u1, TIDE_ENV_POW2);
    TIDE_GLOBAL const float* cond = env_dist + h + row * w;
    uint col = cdf_find(cond, w, u2, TIDE_ENV_POW2);
    real v = ((real)row + cdf_remap(env_dist, row, u1)) / (real)h;
    real u = ((real)col + cdf_remap(cond, col, u2)) / (real)w;
    real pmf = env_dist[h + w * h + row * w + col];
    Vec3 d = env_direction(li, u, v);
    real st = fast_sin(v * TIDE_PI + RL(0.0) * d.x);  // chained: see env_direction
    *pdf = st > RL(0.0) ? pmf * (real)(w * h) / (RL(2.0) * TIDE_PI * TIDE_PI * st) : RL(0.0);
    return d;
}

// Solid angle of triangle (v0, v0 + e1, v0 + e2) seen from x (Van Oosterom and Strackee 1983).
TIDE_FN real triangle_solid_angle(Vec3 x, Vec3 v0, Vec3 e1, Vec3 e2) {
    // Chained against SLP packing (v_chain).
    Vec3 a = v_normalize(v_sub(v0, x));
    Vec3 b = v_normalize(v_sub(v_add(v0, e1), v_chain(x, a.x)));
    Vec3 c = v_normalize(v_sub(v_add(v0, e2), v_chain(x, b.x)));
    real num = fabs(v_dot(a, v_cross(b, c)));
    real den = RL(1.0) + v_dot(a, b) + v_dot(b, c) + v_dot(c, a);
    return RL(2.0) * fast_atan2(num, den);
}
// Spherical sampling of triangles (TIDE_SPHERICAL_TRIANGLES) is used where the solid angle is
// in this range (as pbrt-v4): below it, area sampling is as good and float precision fails
// Arvo's construction; above it, the triangle is nearly a hemisphere.
#define TIDE_SPHERICAL_MIN RL(3e-4)
#define TIDE_SPHERICAL_MAX RL(6.22)
TIDE_FN int use_spherical(real omega) {
#ifdef TIDE_SPHERICAL_TRIANGLES
    return omega > TIDE_SPHERICAL_MIN && omega < TIDE_SPHERICAL_MAX;
#else
    (void)omega;
    return 0;
#endif
}
// Direction uniform in the solid angle of the spherical triangle with unit corners a, b, c
// (Arvo 1995, "Stratified Sampling of Spherical Triangles"): u1 picks the sub-triangle of area
// u1 x Omega, whose new corner c' lies on arc ac; u2 picks the point on arc b c' with the
// right density.
TIDE_FN Vec3 sample_spherical_triangle(Vec3 a, Vec3 b, Vec3 c, real u1, real u2) {
    Vec3 n_ab = v_normalize(v_cross(a, b));
    Vec3 n_ac = v_normalize(v_cross(v_chain(a, n_ab.x), c));  // chained (v_chain)
    Vec3 n_bc = v_normalize(v_cross(v_chain(b, n_ac.x), c));
    Vec3 n_ba = v_neg(n_ab), n_ca = v_neg(n_ac), n_cb = v_neg(n_bc);
    real alpha = fast_acos(fmin(RL(1.0), fmax(-RL(1.0), v_dot(n_ab, n_ac))));
    real beta = fast_acos(fmin(RL(1.0), fmax(-RL(1.0), v_dot(n_bc, n_ba))));
    real gamma = fast_acos(fmin(RL(1.0), fmax(-RL(1.0), v_dot(n_ca, n_cb))));
    real area = alpha + beta + gamma - TIDE_PI;
    real sub = u1 * area;
    // fast_* (Tide's acos and atan2, within 3e-7 rad; the native sin and cos): the library
    // calls stay calls that stop the vectorizer. Chained through `+ 0.0f * previous` against
    // SLP packing (see fresnel_conductor).
    real s = fast_sin(sub - alpha);
    real t = fast_cos(sub - alpha + RL(0.0) * s);
    real cos_alpha = fast_cos(alpha + RL(0.0) * t);
    real sin_alpha = fast_sin(alpha + RL(0.0) * cos_alpha);
    real uu = t - cos_alpha, vv = s + sin_alpha * v_dot(a, b);
    real q = ((vv * t - uu * s) * cos_alpha - vv) / ((vv * s + uu * t) * sin_alpha);
    q = fmin(RL(1.0), fmax(-RL(1.0), q));
    Vec3 c_perp = v_normalize(v_sub(c, v_scale(a, v_dot(c, a))));
    Vec3 c2 = v_add(v_scale(a, q), v_scale(c_perp, sqrt(fmax(RL(0.0), RL(1.0) - q * q))));
    real z = RL(1.0) - u2 * (RL(1.0) - v_dot(c2, b));
    Vec3 perp = v_normalize(v_sub(c2, v_scale(b, v_dot(c2, b))));
    return v_add(v_scale(b, z), v_scale(perp, sqrt(fmax(RL(0.0), RL(1.0) - z * z))));
}

typedef struct {
    Vec3 wi;      // unit direction from the shading point to the light
    Vec3 target;  // end of the shadow ray
    Vec3 le;      // radiance arriving along wi (point lights: intensity / distance^2)
    real pdf;     // solid-angle density of wi given the light (pick not included); delta: 1
    int delta;    // a point light: not reachable by BRDF sampling, so no MIS
    int valid;    // the light can illuminate the shading point along wi
} LightSample;

// Mitsuba's spot falloff towards -wi (wi: from the lit point to the light): 1 within the beam
// width, falling linearly in angle to 0 at the cutoff.
TIDE_FN real spot_falloff(TIDE_GLOBAL const float* table, uint lc, uint li, Vec3 wi) {
    real c = -v_dot(soa_vec3(table, lc, TIDE_LIGHT_N, li), wi);
    real cos_cutoff = TIDE_SOA(table, lc, TIDE_LIGHT_E1, li);
    real cos_beam = TIDE_SOA(table, lc, TIDE_LIGHT_E1 + 1u, li);
    real cutoff = TIDE_SOA(table, lc, TIDE_LIGHT_E1 + 2u, li);
    real ramp = (cutoff - fast_acos(c)) * TIDE_SOA(table, lc, TIDE_LIGHT_E2, li);
    return c > cos_cutoff ? (c >= cos_beam ? RL(1.0) : ramp) : RL(0.0);
}

// Where q (a point less a pinhole's position) falls on the pinhole's image, as Mitsuba's
// projector and spot map it: depth z = q . axis (TIDE_LIGHT_N), u = 1/2 - (q . a1) / z,
// v = 1/2 - (q . a2) / z, with a1, a2 at fields f1, f2 of row li (the image's axes scaled by
// 1 / (2 tan) of half its field of view, pointing where u and v decrease). Returns 1 / z, 0 at
// and behind the pinhole.
TIDE_FN real pinhole_uv(TIDE_GLOBAL const float* table, uint lc, uint li, uint f1, uint f2, Vec3 q,
                        real* u, real* v) {
    real z = v_dot(q, soa_vec3(table, lc, TIDE_LIGHT_N, li));
    real iz = z > RL(0.0) ? RL(1.0) / z : RL(0.0);
    *u = RL(0.5) - v_dot(q, soa_vec3(table, lc, f1, li)) * iz;
    *v = RL(0.5) - v_dot(q, soa_vec3(table, lc, f2, li)) * iz;
    return iz;
}

// What projector li casts on a point at q from it (q = p - its position), as Mitsuba's: the
// image (or the constant) at the point's pinhole uv, times scale pi / (z^2 cos theta) with z the
// depth along the axis (irradiance `E` on the plane z = 1), already over the squared distance:
// E pi scale |q| / z^3. Zero outside the image and behind the pinhole (docs/numerics.md,
// "Projector").
TIDE_FN Vec3 projector_radiance(TIDE_GLOBAL const float* table, uint lc, uint li, TIDE_TEX_PARAMS,
                                Vec3 q) {
    real u, v;
    real iz = pinhole_uv(table, lc, li, TIDE_LIGHT_E1, TIDE_LIGHT_E2, q, &u, &v);
    int inside = iz > RL(0.0) && u >= RL(0.0) && u <= RL(1.0) && v >= RL(0.0) && v <= RL(1.0);
    Vec3 le = soa_vec3(table, lc, TIDE_LIGHT_EMIT, li);
    real tex = TIDE_SOA(table, lc, TIDE_LIGHT_INV_AREA, li);
    if (tex >= RL(0.0)) le = v_mul(le, tex_eval(TIDE_TEX_ARGS, (uint)tex, u, v));
    return v_scale(le, inside ? sqrt(v_length2(q)) * iz * iz * iz : RL(0.0));
}

#ifdef TIDE_SPOT_TEX
// Mitsuba's spot texture: the texture of spot li (none: 1) at the uv of q (from the spot to
// the lit point) on the image spanning its cone, u = 1/2 + x / (2 z tan(cutoff)) and v likewise
// in y, (x, y, z) q in the spot's frame (docs/numerics.md, "Textured emitters").
TIDE_FN Vec3 spot_texture(TIDE_GLOBAL const float* table, uint lc, uint li, TIDE_TEX_PARAMS,
                          Vec3 q) {
    real u, v;
    pinhole_uv(table, lc, li, TIDE_LIGHT_UV, TIDE_LIGHT_UV + 3u, q, &u, &v);
    real tex = TIDE_SOA(table, lc, TIDE_LIGHT_TEX, li);
    Vec3 k = vec3(RL(1.0), RL(1.0), RL(1.0));
    if (tex >= RL(0.0)) k = tex_eval(TIDE_TEX_ARGS, (uint)fmax(tex, RL(0.0)), u, v);
    return k;
}
#endif

#if defined(TIDE_EMIT_TEX) || defined(TIDE_EMIT_SMOOTH)
// Barycentrics (of v1 and v2) of point v0 + d in the plane of triangle (v0, v0 + e1, v0 + e2).
TIDE_FN Bary triangle_barycentrics(Vec3 d, Vec3 e1, Vec3 e2) {
    real d11 = v_dot(e1, e1), d12 = v_dot(e1, e2), d22 = v_dot(e2, e2);
    real r1 = v_dot(d, e1), r2 = v_dot(d, e2);
    real inv = RL(1.0) / (d11 * d22 - d12 * d12);
    Bary b;
    b.b1 = (d22 * r1 - d12 * r2) * inv;
    b.b2 = (d11 * r2 - d12 * r1) * inv;
    return b;
}
#endif

#ifdef TIDE_EMIT_TEX
// The radiance of textured area light li (TIDE_LIGHT_TEX >= 0, else le) at its point of
// barycentrics b (a triangle) or of unit outward direction n from its centre (a sphere): the
// texture at the uv extend gives a hit there (docs/numerics.md, "Textured emitters").
TIDE_FN Vec3 area_light_radiance(TIDE_GLOBAL const float* table, uint lc, uint li, TIDE_TEX_PARAMS,
                                 int sphere, Bary b, Vec3 n, Vec3 le) {
    real tex = TIDE_SOA(table, lc, TIDE_LIGHT_TEX, li);
    real k[6];  // the uvs of a triangle's vertices, a sphere's quaternion
    for (uint i = 0; i < 6u; ++i) k[i] = TIDE_SOA(table, lc, TIDE_LIGHT_UV + i, li);
    real b0 = RL(1.0) - b.b1 - b.b2;
    real u = b0 * k[0] + b.b1 * k[2] + b.b2 * k[4], v = b0 * k[1] + b.b1 * k[3] + b.b2 * k[5];
    Vec3 f = n;
#ifdef TIDE_SPHERE_FRAMES  // the rotation of its texture frame
    f = quat_rotate_inverse(k[0], k[1], k[2], k[3], n);
#endif
    u = sphere ? sphere_u(f) : u;
    v = sphere ? sphere_v(f) : v;
    return tex >= RL(0.0) ? tex_eval(TIDE_TEX_ARGS, (uint)fmax(tex, RL(0.0)), u, v) : le;
}
#endif

#ifdef TIDE_EMIT_SMOOTH
// The emitting normal of triangle light li at barycentrics b: its vertex normals interpolated
// and normalized (Mitsuba's mesh sample_position), else (none, or they cancel) its face's ng.
TIDE_FN Vec3 light_smooth_normal(TIDE_GLOBAL const float* table, uint lc, uint li, Bary b,
                                 Vec3 ng) {
    Vec3 n0 = soa_vec3(table, lc, TIDE_LIGHT_VN, li),
         n1 = soa_vec3(table, lc, TIDE_LIGHT_VN + 3u, li),
         n2 = soa_vec3(table, lc, TIDE_LIGHT_VN + 6u, li);
    Vec3 n = v_add(v_scale(n0, RL(1.0) - b.b1 - b.b2), v_add(v_scale(n1, b.b1), v_scale(n2, b.b2)));
    real len2 = v_length2(n);
    return len2 > RL(1e-20) ? v_scale(n, fast_rsqrt(len2)) : ng;
}
#endif

// Next-event sample of light li from p: the shading point offset to the side it leaves on,
// so an emitting sphere through the shading point knows which side it is seen from.
TIDE_FN LightSample light_sample(TIDE_GLOBAL const float* table, LightInfo info, TIDE_TEX_PARAMS,
                                 uint li, Vec3 p, real u1, real u2) {
    uint lc = info.count;
    real kind = light_kind(table, lc, li);
    Vec3 lp = soa_vec3(table, lc, TIDE_LIGHT_P, li);
    LightSample s;
    s.le = soa_vec3(table, lc, TIDE_LIGHT_EMIT, li);
    s.delta = 0;
    // Area lights: a point y with emitting normal ny and density pdf_area per unit area.
    // Or a direction uniform in a solid angle (cone = 1) of density cone_pdf.
    Vec3 y = lp, ny = vec3(RL(0.0), RL(0.0), RL(1.0));
    real pdf_area = RL(0.0), cone_pdf = RL(0.0);
    int area_light = 0, cone = 0;
#ifdef TIDE_EMIT_TEX
    Bary eb;  // the point for its texture: a triangle's barycentrics,
    eb.b1 = eb.b2 = RL(0.0);
    Vec3 out = ny;  // a sphere's unit direction from its centre
#endif
    Vec3 n_off = ny;  // the side the shadow ray's target leaves on: the emitting normal's
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_TRIANGLE)) {
        Vec3 e1 = soa_vec3(table, lc, TIDE_LIGHT_E1, li),
             e2 = soa_vec3(table, lc, TIDE_LIGHT_E2, li);
        Bary b = sample_triangle_uniform(u1, u2);
        y = v_add(lp, v_add(v_scale(e1, b.b1), v_scale(e2, b.b2)));
        ny = soa_vec3(table, lc, TIDE_LIGHT_N, li);
        pdf_area = TIDE_SOA(table, lc, TIDE_LIGHT_INV_AREA, li);
        area_light = 1;
#ifdef TIDE_SPHERICAL_TRIANGLES
        real omega = triangle_solid_angle(p, lp, e1, e2);
        if (use_spherical(
                omega)) {  // the point where a direction uniform in the solid angle meets it
            Vec3 w = sample_spherical_triangle(v_normalize(v_sub(lp, p)),
                                               v_normalize(v_sub(v_add(lp, e1), p)),
                                               v_normalize(v_sub(v_add(lp, e2), p)), u1, u2);
            real tt = v_dot(ny, v_sub(lp, p)) / v_dot(ny, w);
            y = v_add(p, v_scale(w, tt));
            cone_pdf = RL(1.0) / omega;
            cone = 1;
#if defined(TIDE_EMIT_TEX) || defined(TIDE_EMIT_SMOOTH)
            b = triangle_barycentrics(v_sub(y, lp), e1, e2);
#endif
        }
#endif
#ifdef TIDE_EMIT_TEX
        eb = b;
#endif
        n_off = ny;
#ifdef TIDE_EMIT_SMOOTH
        // Mitsuba's mesh sample_position: the interpolated vertex normal at the point emits
        // (its side and cosine); the target still leaves on the face's side towards p.
        ny = light_smooth_normal(table, lc, li, b, ny);
        n_off = v_dot(n_off, v_sub(p, y)) < RL(0.0) ? v_neg(n_off) : n_off;
#endif
    }
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_SPHERE)) {
        real r = TIDE_SOA(table, lc, TIDE_LIGHT_E1, li);
        real sign = TIDE_SOA(table, lc, TIDE_LIGHT_E1 + 1u, li);
        Vec3 n = sphere_sample_normal(lp, r, p, u1, u2);
        y = v_add(lp, v_scale(n, r));
        ny = v_scale(n, sign);
        n_off = ny;
#ifdef TIDE_EMIT_TEX
        out = n;
#endif
        real d2 = v_length2(v_sub(p, lp));
        cone = d2 > r * r;
        cone_pdf = sphere_cone_pdf(r * r, d2);
        pdf_area = TIDE_SOA(table, lc, TIDE_LIGHT_INV_AREA, li);
        area_light = 1;
    }
#ifdef TIDE_EMIT_TEX
    if (area_light)
        s.le = area_light_radiance(table, lc, li, TIDE_TEX_ARGS,
                                   TIDE_LIGHT_IS(kind, TIDE_LIGHT_SPHERE), eb, out, s.le);
#endif
    Vec3 d = v_sub(y, p);
    real dist2 = v_length2(d);
    Vec3 wi = v_scale(d, fast_rsqrt(dist2));
    real cos_l = -v_dot(ny, wi);
    s.wi = wi;
    s.target = offset_ray_origin(y, n_off);
    s.pdf = cone ? cone_pdf : (cos_l > RL(0.0) ? pdf_area * dist2 / cos_l : RL(0.0));
    s.valid = area_light && cos_l > RL(0.0) && dist2 > RL(0.0);
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_POINT) || TIDE_LIGHT_IS(kind, TIDE_LIGHT_SPOT) ||
        TIDE_LIGHT_IS(kind, TIDE_LIGHT_PROJECTOR)) {
        // The shadow ray stops 1e-4 of the distance short of the light (pbrt's and Mitsuba's
        // ShadowEpsilon), so a point light lying on a surface is not hidden by that surface.
        s.target = v_sub(lp, v_scale(d, RL(1e-4)));
        s.le = v_scale(s.le, RL(1.0) / dist2);
        s.pdf = RL(1.0);
        s.delta = 1;
        s.valid = dist2 > RL(0.0);
    }
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_SPOT)) s.le = v_scale(s.le, spot_falloff(table, lc, li, wi));
#ifdef TIDE_SPOT_TEX
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_SPOT))
        s.le = v_mul(s.le, spot_texture(table, lc, li, TIDE_TEX_ARGS, v_scale(d, -RL(1.0))));
#endif
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_PROJECTOR)) {
        s.le = projector_radiance(table, lc, li, TIDE_TEX_ARGS, v_scale(d, -RL(1.0)));
        s.valid = s.valid && v_length2(s.le) > RL(0.0);
    }
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_DIRECTIONAL)) {
        s.wi = v_scale(soa_vec3(table, lc, TIDE_LIGHT_N, li), -RL(1.0));
        s.target = v_add(p, v_scale(s.wi, info.scene_diameter));
        s.pdf = RL(1.0);
        s.delta = 1;
        s.valid = 1;
    }
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_ENV)) {
        s.wi = sample_uniform_sphere(u1, u2);
        s.pdf = RL(0.25) * TIDE_INV_PI;
#ifdef TIDE_ENV_MAP
        s.wi = env_map_sample(TIDE_TEX_ARGS, info, u1, u2, &s.pdf);
#endif
        s.target = v_add(p, v_scale(s.wi, info.scene_diameter));
        s.le = env_radiance(table, info, TIDE_TEX_ARGS, s.wi);
        s.valid = s.pdf > RL(0.0);
    }
    return s;
}

// Solid-angle density with which next-event estimation samples environment direction d.
TIDE_FN real env_pdf(TIDE_TEX_PARAMS, LightInfo info, Vec3 d) {
#ifdef TIDE_ENV_MAP
    return env_map_pdf(TIDE_TEX_ARGS, info, d);
#else
    (void)d;
    return RL(0.25) * TIDE_INV_PI;
#endif
}

// Solid-angle density with which next-event estimation from x, having picked light li,
// reaches its point at distance^2 dist2 and cosine cos_light (area lights).
TIDE_FN real light_pdf_hit(TIDE_GLOBAL const float* table, uint lc, uint li, Vec3 x, real dist2,
                           real cos_light) {
    real kind = light_kind(table, lc, li);
    real inv_area = TIDE_SOA(table, lc, TIDE_LIGHT_INV_AREA, li);
    real pdf = cos_light > RL(0.0) ? inv_area * dist2 / cos_light : RL(0.0);
#ifdef TIDE_SPHERICAL_TRIANGLES
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_TRIANGLE)) {
        real omega = triangle_solid_angle(x, soa_vec3(table, lc, TIDE_LIGHT_P, li),
                                          soa_vec3(table, lc, TIDE_LIGHT_E1, li),
                                          soa_vec3(table, lc, TIDE_LIGHT_E2, li));
        pdf = use_spherical(omega) && cos_light > RL(0.0) ? RL(1.0) / omega : pdf;
    }
#endif
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_SPHERE)) {
        Vec3 c = soa_vec3(table, lc, TIDE_LIGHT_P, li);
        real r = TIDE_SOA(table, lc, TIDE_LIGHT_E1, li);
        pdf = sphere_pdf(c, r, x, dist2, cos_light);
    }
    return pdf;
}

// Light picking by potential contribution (TIDE_PICK_CONTRIBUTION), as in the lecture
// (Bikker, "BRDFs", docs/brdfs.md): each light's weight is a bound-like estimate of the
// irradiance it can bring to point x with normal n (mean emission x projected size x a cosine
// bound / distance^2). It is zero only where the light cannot contribute at all: x behind a
// one-sided emitter, or the light's bounding sphere wholly below the surface. Distances are
// clamped to the bounding radius.
TIDE_FN real light_weight(TIDE_GLOBAL const float* table, uint lc, uint li, Vec3 x, Vec3 n) {
    real kind = light_kind(table, lc, li);
    Vec3 lp = soa_vec3(table, lc, TIDE_LIGHT_P, li);
    Vec3 le = soa_vec3(table, lc, TIDE_LIGHT_EMIT, li);
    real level = (le.x + le.y + le.z) * (RL(1.0) / RL(3.0));
    // Bounding sphere (centre c, radius r), projected area and the one-sided test.
    Vec3 c = lp;
    real r = RL(0.0), size = RL(1.0);
    int front = 1;
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_TRIANGLE)) {
        Vec3 e1 = soa_vec3(table, lc, TIDE_LIGHT_E1, li),
             e2 = soa_vec3(table, lc, TIDE_LIGHT_E2, li);
        c = v_add(lp, v_scale(v_add(e1, e2), RL(1.0) / RL(3.0)));
        r = sqrt(fmax(v_length2(v_sub(lp, c)), fmax(v_length2(v_sub(v_add(lp, e1), c)),
                                                    v_length2(v_sub(v_add(lp, e2), c)))));
        size = RL(1.0) / TIDE_SOA(table, lc, TIDE_LIGHT_INV_AREA, li);
        front = v_dot(soa_vec3(table, lc, TIDE_LIGHT_N, li), v_sub(x, lp)) > RL(0.0);
#ifdef TIDE_EMIT_SMOOTH  // a shading normal may face x from behind the face
        front = 1;
#endif
    }
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_SPHERE)) {
        r = TIDE_SOA(table, lc, TIDE_LIGHT_E1, li);
        size = TIDE_PI * r * r;
        real sign = TIDE_SOA(table, lc, TIDE_LIGHT_E1 + 1u, li);
        front = (v_length2(v_sub(x, c)) > r * r) == (sign > RL(0.0));
    }
    Vec3 d = v_sub(c, x);
    real d2 = fmax(v_length2(d), r * r + RL(1e-30));
    // cos of max(0, angle to the centre - angular radius): a bound over the light's directions.
    real cos_c = v_dot(n, d) * fast_rsqrt(d2);
    real sin_c = sqrt(fmax(RL(0.0), RL(1.0) - cos_c * cos_c));
    real sin_r = fmin(RL(1.0), r * fast_rsqrt(d2)),
         cos_r = sqrt(fmax(RL(0.0), RL(1.0) - sin_r * sin_r));
    real cos_bound = cos_sub_clamped(sin_c, cos_c, sin_r, cos_r);
    real w = front ? level * size * fmax(cos_bound, RL(0.0)) / d2 : RL(0.0);
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_ENV)) w = TIDE_PI * level;
    if (TIDE_LIGHT_IS(kind, TIDE_LIGHT_DIRECTIONAL)) w = level;  // the most irradiance it gives
    return w;
}

#ifndef TIDE_LIGHT_COUNT
#define TIDE_LIGHT_COUNT lc
#endif
// The weights of all lights at (x, n) into w[0, lc), and their sum.
TIDE_FN real light_weights(TIDE_GLOBAL const float* table, uint lc, Vec3 x, Vec3 n, real* w) {
    real sum = RL(0.0);
    for (uint k = 0; k < TIDE_LIGHT_COUNT; ++k) {
        w[k] = light_weight(table, lc, k, x, n);
        sum += w[k];
    }
    return sum;
}
// The light whose prefix sum of the weights w first exceeds u x sum (the last one with a
// weight). *weight gets the picked light's weight (its probability times sum).
TIDE_FN uint light_pick_weighted(const real* w, uint lc, real sum, real u, real* weight) {
    (void)lc;
    real target = u * sum, acc = RL(0.0), picked_w = RL(0.0);
    uint pick = 0u;
    int found = 0;
    for (uint k = 0; k < TIDE_LIGHT_COUNT; ++k) {
        acc += w[k];
        int take = !found && w[k] > RL(0.0);
        pick = take ? k : pick;
        picked_w = take ? w[k] : picked_w;
        found = found || (w[k] > RL(0.0) && acc > target);
    }
    *weight = picked_w;
    return pick;
}
#endif
