// Mitsuba's normalmap and bumpmap (built with TIDE_NORMAL_MAP, TIDE_BUMP_MAP): a material whose
// BRDF is evaluated in a frame turned by a normal from a texture, with Mitsuba's conventions
// (docs/numerics.md, "Normal and bump maps"):
//   - the base frame: n0 the shading normal (winding side), s0 = dp/du made orthogonal to n0,
//     t0 = n0 x s0; a twosided around the map mirrors it on the back (n0 -> -n0, s0, t0 kept);
//   - the perturbation, in the base frame: 2 rgb - 1 of the normal map, or the normal of
//     (dp/du + (scale dh/du) n0) x (dp/dv + (scale dh/dv) n0) turned to the geometric side;
//   - its tangents flipped (n -> (-n.x, -n.y, n.z)) where the viewer sees its back
//     (flip_invalid_normals), then normalized; the frame's tangent: (1, 0, 0) made orthogonal
//     to it for a normal map, the world dp/du made orthogonal to the local normal for a bump
//     map (Mitsuba 3.9.1's, which mixes the two spaces);
//   - a direction counts only where it lies on the same side of the base and the perturbed
//     normals, and is weighted by Estevez et al.'s shadowing function of its base-frame angle
//     (use_shadowing_function).
#ifndef TIDE_SHARED_PERTURB_H
#define TIDE_SHARED_PERTURB_H
#include "brdf_common.h"
#include "texture.h"

// What the BRDF's directions are checked and weighted with (perturb_weight).
typedef struct {
    Vec3 nb;  // the base normal on the side of the frame the map was applied in
    Vec3 np;  // the perturbed normal, world space (before a twosided inside turns it)
    real a2;  // the shadowing function's alpha^2, 0 without it
    int on;   // the material is perturbed (else perturb_weight is 1)
} Perturb;

// The bump map's normal in the base frame (s0, t0, n0), unnormalized: grad is scale x the
// height's (d/du, d/dv); the surface derivatives lose their n0 components and gain the
// height's, and their cross product is turned to the side of the geometric normal ng.
TIDE_FN Vec3 bump_normal(Vec3 grad, Vec3 dpdu, Vec3 dpdv, Vec3 s0, Vec3 t0, Vec3 n0, Vec3 ng) {
    Vec3 du = v_add(dpdu, v_scale(n0, grad.x - v_dot(n0, dpdu)));
    Vec3 dv = v_add(dpdv, v_scale(n0, grad.y - v_dot(n0, dpdv)));
    Vec3 c = v_cross(du, dv);
    c = v_scale(c, v_dot(ng, c) < RL(0.0) ? -RL(1.0) : RL(1.0));
    return vec3(v_dot(c, s0), v_dot(c, t0), v_dot(c, n0));
}

// Squared tangent of the angle between a unit vector whose cosine with the axis is c and the
// axis; huge (not infinite) at c = 0.
TIDE_FN real perturb_tan2(real c) {
    real c2 = c * c;
    return fmax(RL(0.0), RL(1.0) - c2) / fmax(c2, RL(1e-30));
}

// The BRDF frame of a perturbed material for the viewer direction wo (world), from the
// perturbation nl in the base frame (s0, t0, n0: n0 on the winding side); dpdu for a bump
// map's tangent. Fills *pt.
TIDE_FN Frame perturbed_frame(uint flags, Vec3 nl, Vec3 s0, Vec3 t0, Vec3 n0, Vec3 dpdu, Vec3 wo,
                              Perturb* pt) {
    int inside = (flags & TIDE_BRDF_F_TWOSIDED_INSIDE) != 0u;
    Frame base;
    base.t = s0;
    base.b = t0;
    base.n = v_scale(n0, !inside && v_dot(wo, n0) < RL(0.0) ? -RL(1.0) : RL(1.0));
    Vec3 wl = frame_to_local(base, wo);
    int flip = (flags & TIDE_BRDF_F_NO_FLIP) == 0u && wl.z * v_dot(wl, nl) <= RL(0.0);
    nl = vec3(flip ? -nl.x : nl.x, flip ? -nl.y : nl.y, nl.z);
    real len2 = v_length2(nl);
    int ok = len2 > RL(0.0) && is_finite_bits(len2);
    Vec3 n =
        v_select(ok, v_scale(nl, fast_rsqrt(ok ? len2 : RL(1.0))), vec3(RL(0.0), RL(0.0), RL(1.0)));
    int bump = (flags & TIDE_BRDF_F_BUMP_MAP) != 0u;
    Vec3 a = v_select(bump, dpdu, vec3(RL(1.0), RL(0.0), RL(0.0)));
    Vec3 s = v_sub(a, v_scale(n, v_dot(n, a)));
    real slen2 = v_length2(s);
    int sok = slen2 > RL(0.0) && is_finite_bits(slen2);
    s = v_select(sok, v_scale(s, fast_rsqrt(sok ? slen2 : RL(1.0))),
                 vec3(RL(0.0), RL(1.0), RL(0.0)));
    Frame f;
    f.t = frame_to_world(base, s);
    f.b = frame_to_world(base, v_cross(n, s));
    f.n = frame_to_world(base, n);
    pt->nb = base.n;
    pt->np = f.n;
    pt->a2 = (flags & TIDE_BRDF_F_NO_SHADOWING) != 0u
                 ? RL(0.0)
                 : fmin(RL(0.125) * perturb_tan2(n.z), RL(1.0));
    pt->on = 1;
    // A twosided inside the map: the BRDF sees the perturbed normal's back as its front.
    f.n = v_scale(f.n, inside && v_dot(wo, f.n) < RL(0.0) ? -RL(1.0) : RL(1.0));
    return f;
}

// The factor of a perturbed material's BRDF for direction w (world, towards the light or the
// continuation): 0 unless w lies on the same side of the base and the perturbed normals, else
// the shadowing function 2 / (1 + sqrt(1 + alpha^2 tan^2)) of w's angle to the base normal.
TIDE_FN real perturb_weight(Perturb pt, Vec3 w) {
    real cb = v_dot(w, pt.nb), cp = v_dot(w, pt.np);
    real g = RL(2.0) / (RL(1.0) + sqrt(RL(1.0) + pt.a2 * perturb_tan2(cb)));
    return pt.on ? (cb * cp > RL(0.0) ? g : RL(0.0)) : RL(1.0);
}

// The perturbation of material mi (flags: its BRDF flags) at texture coordinates (u, v) in the
// base frame, unnormalized: the normal map's 2 rgb - 1 or bump_normal.
TIDE_FN Vec3 perturbation(uint flags, TIDE_GLOBAL const float* materials, uint mat_count, uint mi,
                          TIDE_TEX_PARAMS, real u, real v, Vec3 dpdu, Vec3 dpdv, Vec3 s0, Vec3 t0,
                          Vec3 n0, Vec3 ng) {
    uint tex = (uint)TIDE_SOA(materials, mat_count, TIDE_MAT_MAP_TEX, mi);
    Vec3 nl = vec3(RL(0.0), RL(0.0), RL(1.0));
    int bump = (flags & TIDE_BRDF_F_BUMP_MAP) != 0u;
    (void)bump;
    (void)dpdv;
    (void)ng;
#ifdef TIDE_NORMAL_MAP
    if (!bump)
        nl = v_sub(v_scale(tex_eval(TIDE_TEX_ARGS, tex, u, v), RL(2.0)),
                   vec3(RL(1.0), RL(1.0), RL(1.0)));
#endif
#ifdef TIDE_BUMP_MAP
    real scale = TIDE_SOA(materials, mat_count, TIDE_MAT_BUMP_SCALE, mi);
    if (bump)
        nl = bump_normal(v_scale(tex_grad(TIDE_TEX_ARGS, tex, u, v), scale), dpdu, dpdv, s0, t0, n0,
                         ng);
#endif
    return nl;
}
#endif
