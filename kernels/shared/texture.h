// Textures (built with TIDE_TEXTURES): RGB bitmaps, bilinear or nearest, repeat, clamp or mirror
// (TIDE_TEX_MIRROR: texel i of the doubled period 2n reads texel 2n - 1 - i from n on), and
// checkerboards, as Mitsuba 3 evaluates them. Texel (x, y) of a bitmap has its centre at
// uv ((x + 0.5) / width, (y + 0.5) / height); v = 0 is the top row.
#ifndef TIDE_SHARED_TEXTURE_H
#define TIDE_SHARED_TEXTURE_H
#include "kernel_args.h"  // TIDE_TEX_PARAMS, TIDE_TEX_ARGS
#include "scene_types.h"

// The texture tables travel as separate parameters (not a struct of pointers, which
// Oclgrind's uninitialized-value tracking loses): tex_info is TIDE_TEXI_FIELDS x tex_count,
// tex_params TIDE_TEXF_FIELDS x tex_count, both field-major; texels holds every bitmap, RGB;
// env_dist is the environment map's sampling distribution (lights.h).

TIDE_FN int tex_wrap(int i, int n, int clamp, int mirror) {
    int period = mirror ? 2 * n : n;
    int r = i % period;
    int rep = r < 0 ? r + period : r;
    rep = rep >= n ? period - 1 - rep : rep;
    int clamped = i < 0 ? 0 : (i >= n ? n - 1 : i);
    return clamp ? clamped : rep;
}

TIDE_FN Vec3 tex_texel(TIDE_GLOBAL const float* texels, uint offset, int w, int x, int y) {
    uint k = offset + 3u * (uint)(y * w + x);
    return vec3(texels[k], texels[k + 1u], texels[k + 2u]);
}

// Entry k of texture id's to_uv map (u' = m0 u + m1 v + m2, v' = m3 u + m4 v + m5).
TIDE_FN real tex_uv_map(TIDE_GLOBAL const float* tex_params, uint tex_count, uint id, uint k) {
    return TIDE_SOA(tex_params, tex_count, TIDE_TEXF_UV + k, id);
}

// The four texels a bitmap lookup reads and their bilinear weights (nearest filtering: the
// nearest texel with weight 0 for the others).
typedef struct {
    uint offset;  // the bitmap's first float in texels
    int w, h, x0, x1, y0, y1;
    real ax, ay;  // weights of column x1 and row y1
    int nearest;
} TexTaps;

// The taps of bitmap id at mapped coordinates (u, v), whose fractions are (fu, fv); `bitmap` 0
// (a checkerboard) reads texel 0 of a 1 x 1 image.
TIDE_FN TexTaps tex_taps(TIDE_TEX_PARAMS, uint id, real u, real v, real fu, real fv, int bitmap) {
    uint n = tex_count;
    TexTaps t;
    t.offset = bitmap ? TIDE_SOA(tex_info, n, TIDE_TEXI_OFFSET, id) : 0u;
    t.w = bitmap ? (int)TIDE_SOA(tex_info, n, TIDE_TEXI_WIDTH, id) : 1;
    t.h = bitmap ? (int)TIDE_SOA(tex_info, n, TIDE_TEXI_HEIGHT, id) : 1;
    uint flags = TIDE_SOA(tex_info, n, TIDE_TEXI_FLAGS, id);
    // Wrap before scaling, so huge coordinates do not lose the fraction in the int conversion.
    int cu = (flags & TIDE_TEX_F_CLAMP_U) != 0u, cv = (flags & TIDE_TEX_F_CLAMP_V) != 0u;
    int mirror = 0;
#ifdef TIDE_TEX_MIRROR
    mirror = (flags & TIDE_TEX_F_MIRROR) != 0u;  // wrapped by the doubled period
    fu = mirror ? u - RL(2.0) * floor(RL(0.5) * u) : fu;
    fv = mirror ? v - RL(2.0) * floor(RL(0.5) * v) : fv;
#endif
    real su = cu ? fmin(fmax(u, RL(0.0)), RL(1.0)) : fu;
    real sv = cv ? fmin(fmax(v, RL(0.0)), RL(1.0)) : fv;
    real x = su * (real)t.w - RL(0.5), y = sv * (real)t.h - RL(0.5);
    t.nearest = (flags & TIDE_TEX_F_NEAREST) != 0u;
    real fx = floor(t.nearest ? x + RL(0.5) : x), fy = floor(t.nearest ? y + RL(0.5) : y);
    t.ax = t.nearest ? RL(0.0) : x - fx;
    t.ay = t.nearest ? RL(0.0) : y - fy;
    t.x0 = tex_wrap((int)fx, t.w, cu, mirror);
    t.x1 = tex_wrap((int)fx + 1, t.w, cu, mirror);
    t.y0 = tex_wrap((int)fy, t.h, cv, mirror);
    t.y1 = tex_wrap((int)fy + 1, t.h, cv, mirror);
    return t;
}

TIDE_FN Vec3 tex_eval(TIDE_TEX_PARAMS, uint id, real u0, real v0) {
    uint n = tex_count;
    real m0 = tex_uv_map(tex_params, n, id, 0u), m1 = tex_uv_map(tex_params, n, id, 1u);
    real m2 = tex_uv_map(tex_params, n, id, 2u), m3 = tex_uv_map(tex_params, n, id, 3u);
    real m4 = tex_uv_map(tex_params, n, id, 4u), m5 = tex_uv_map(tex_params, n, id, 5u);
    real u = m0 * u0 + m1 * v0 + m2, v = m3 * u0 + m4 * v0 + m5;
    uint kind = TIDE_SOA(tex_info, n, TIDE_TEXI_KIND, id);
    // Straight-line code for every kind (a return per kind becomes a switch, which stops PoCL's
    // vectorizer): a checkerboard reads a clamped texel it then ignores (texels has at least
    // one RGB value, device_scene.cpp), nearest filtering is bilinear with zero weights.
    // Checkerboard: colour0 where both fractional coordinates are above 1/2 or both are not.
    real fu = u - floor(u), fv = v - floor(v);
    int even = (fu > RL(0.5)) == (fv > RL(0.5));
    Vec3 checker = v_select(even, soa_vec3(tex_params, n, TIDE_TEXF_COLOR0, id),
                            soa_vec3(tex_params, n, TIDE_TEXF_COLOR1, id));
    int bitmap = kind == TIDE_TEX_BITMAP;  // a mesh attribute too reads a 1 x 1 texel 0
    TexTaps t = tex_taps(TIDE_TEX_ARGS, id, u, v, fu, fv, bitmap);
    Vec3 top = v_add(v_scale(tex_texel(texels, t.offset, t.w, t.x0, t.y0), RL(1.0) - t.ax),
                     v_scale(tex_texel(texels, t.offset, t.w, t.x1, t.y0), t.ax));
    Vec3 bottom = v_add(v_scale(tex_texel(texels, t.offset, t.w, t.x0, t.y1), RL(1.0) - t.ax),
                        v_scale(tex_texel(texels, t.offset, t.w, t.x1, t.y1), t.ax));
    return v_select(bitmap, v_add(v_scale(top, RL(1.0) - t.ay), v_scale(bottom, t.ay)), checker);
}

// Luminance of an RGB texel, Mitsuba's (the weights of linear sRGB's Y).
TIDE_FN real tex_luminance(Vec3 c) {
    return RL(0.212671) * c.x + RL(0.715160) * c.y + RL(0.072169) * c.z;
}

// The gradient (d/du, d/dv, in x and y) of bitmap id's luminance at surface coordinates (u0,
// v0), as Mitsuba's eval_1_grad: the derivative of the bilinear patch between the four texels
// the lookup reads (so constant in u across a texel cell, docs/numerics.md "Normal and bump
// maps"), through the to_uv map by the chain rule; zero with nearest filtering.
TIDE_FN Vec3 tex_grad(TIDE_TEX_PARAMS, uint id, real u0, real v0) {
    uint n = tex_count;
    real m0 = tex_uv_map(tex_params, n, id, 0u), m1 = tex_uv_map(tex_params, n, id, 1u);
    real m3 = tex_uv_map(tex_params, n, id, 3u), m4 = tex_uv_map(tex_params, n, id, 4u);
    real u = m0 * u0 + m1 * v0 + tex_uv_map(tex_params, n, id, 2u);
    real v = m3 * u0 + m4 * v0 + tex_uv_map(tex_params, n, id, 5u);
    TexTaps t = tex_taps(TIDE_TEX_ARGS, id, u, v, u - floor(u), v - floor(v), 1);
    real f00 = tex_luminance(tex_texel(texels, t.offset, t.w, t.x0, t.y0));
    real f10 = tex_luminance(tex_texel(texels, t.offset, t.w, t.x1, t.y0));
    real f01 = tex_luminance(tex_texel(texels, t.offset, t.w, t.x0, t.y1));
    real f11 = tex_luminance(tex_texel(texels, t.offset, t.w, t.x1, t.y1));
    real dx = (RL(1.0) - t.ay) * (f10 - f00) + t.ay * (f11 - f01);
    real dy = (RL(1.0) - t.ax) * (f01 - f00) + t.ax * (f11 - f10);
    real scale = t.nearest ? RL(0.0) : RL(1.0);
    dx *= scale * (real)t.w;
    dy *= scale * (real)t.h;
    return vec3(dx * m0 + dy * m3, dx * m1 + dy * m4, RL(0.0));
}

// Environment map coordinates of world direction d (Mitsuba's envmap: u from atan2(x, -z), v
// from acos(y), in the map's frame; world_to_map is a rotation).
TIDE_FN real env_u(LightInfo li, Vec3 d) {
    real x = li.env_m00 * d.x + li.env_m01 * d.y + li.env_m02 * d.z;
    real z = li.env_m20 * d.x + li.env_m21 * d.y + li.env_m22 * d.z;
    real u = fast_atan2(x, -z) * (RL(0.5) * TIDE_INV_PI);
    return u - floor(u);
}
TIDE_FN real env_v(LightInfo li, Vec3 d) {
    real y = li.env_m10 * d.x + li.env_m11 * d.y + li.env_m12 * d.z;
    return fast_acos(y) * TIDE_INV_PI;
}
// World direction of map coordinates (u, v): the inverse of env_u, env_v.
TIDE_FN Vec3 env_direction(LightInfo li, real u, real v) {
    real theta = v * TIDE_PI, phi = u * RL(2.0) * TIDE_PI;
    // Chained through `+ 0.0f * previous` against SLP packing (see fresnel_conductor).
    real st = fast_sin(theta);
    real ct = fast_cos(theta + RL(0.0) * st);
    real sp = fast_sin(phi + RL(0.0) * ct);
    real cp = fast_cos(phi + RL(0.0) * sp);
    Vec3 m = vec3(st * sp, ct, -st * cp);
    return vec3(li.env_m00 * m.x + li.env_m10 * m.y + li.env_m20 * m.z,
                li.env_m01 * m.x + li.env_m11 * m.y + li.env_m21 * m.z,
                li.env_m02 * m.x + li.env_m12 * m.y + li.env_m22 * m.z);
}
TIDE_FN Vec3 env_map_eval(TIDE_TEX_PARAMS, LightInfo li, Vec3 d) {
    return tex_eval(TIDE_TEX_ARGS, (uint)li.env_tex, env_u(li, d), env_v(li, d));
}
#endif
