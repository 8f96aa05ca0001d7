// shade_lambert: one bounce at Lambertian surfaces, for every path in the extension queue.
// Adds MIS-weighted emission when the ray hit an emitter, prepares a next-event shadow ray to a
// light point (flag TIDE_PATH_SHADOW), samples the cosine-weighted continuation and applies
// Russian roulette (flag TIDE_PATH_ALIVE). compact then turns the flags into queues.
// Inputs: queue[0, n) of slots with their hit records. Outputs: flags, rad, org/dir, tp, sh_*.
#include "shared/geometry.h"
#include "shared/lights.h"
#include "shared/path_state.h"
#include "shared/rng.h"
#include "shared/sampling.h"

// Shading normal: the geometric normal turned towards the incoming ray (two-sided surfaces).
TIDE_FN Vec3 facing_normal(Vec3 n, Vec3 dir) { return v_dot(n, dir) < 0.0f ? n : v_neg(n); }

__kernel void shade_lambert(TIDE_PS_PARAMS __global const uint* restrict queue, uint n,
                            __global const Triangle* restrict tris,
                            __global const uint* restrict tri_material,
                            __global const Material* restrict materials,
                            __global const uint* restrict light_prim,
                            __global const float* restrict light_cdf, LightInfo lights,
                            uint max_depth, uint rr_depth, uint seed) {
    uint i = get_global_id(0);
    if (i >= n) return;
    uint slot = queue[i];
    uint prim = ps_hit_prim[slot];
    if (prim == TIDE_NO_HIT) {  // escaped: no environment light yet
        ps_flags[slot] = 0u;
        return;
    }
    uint depth = ps_depth[slot], pixel = ps_pixel[slot], sample = ps_sample[slot];
    Triangle tri = tris[prim];
    Material mat = materials[tri_material[prim]];
    Vec3 dir = vec3(ps_dir_x[slot], ps_dir_y[slot], ps_dir_z[slot]);
    Vec3 ng = v_normalize(tri_normal(tri));
    Vec3 p = tri_point(tri, ps_hit_b1[slot], ps_hit_b2[slot]);
    Vec3 tp = vec3(ps_tp_r[slot], ps_tp_g[slot], ps_tp_b[slot]);
    Vec3 rad = vec3(ps_rad_r[slot], ps_rad_g[slot], ps_rad_b[slot]);

    // Emission, one-sided along the winding normal. BRDF-sampled hits are weighted against
    // the chance that next-event estimation picked the same point.
    float cos_emit = -v_dot(ng, dir);
    Vec3 le = vec3(mat.emit_r, mat.emit_g, mat.emit_b);
    if (cos_emit > 0.0f && v_max_component(le) > 0.0f) {
        float t = ps_hit_t[slot];
        float w = depth == 0u ? 1.0f
                              : power_heuristic(ps_pdf_prev[slot],
                                                light_pdf_solid_angle(lights, t * t, cos_emit));
        rad = v_add(rad, v_scale(v_mul(tp, le), w));
    }
    ps_rad_r[slot] = rad.x;
    ps_rad_g[slot] = rad.y;
    ps_rad_b[slot] = rad.z;
    if (depth + 2u > max_depth) {  // no longer path may reach the film
        ps_flags[slot] = 0u;
        return;
    }

    Vec3 ns = facing_normal(ng, dir);
    Vec3 albedo = vec3(mat.albedo_r, mat.albedo_g, mat.albedo_b);
    Vec3 org = offset_ray_origin(p, ns);
    uint flags = 0u;

    // Next-event estimation: a uniform point on a light picked by area.
    Rand4 rl = rand4(seed, pixel, sample, depth, TIDE_RNG_LIGHT);
    if (lights.count > 0u) {
        uint lprim = light_prim[light_pick(light_cdf, lights.count, rl.a)];
        Triangle ltri = tris[lprim];
        Bary b = sample_triangle_uniform(rl.b, rl.c);
        Vec3 y = tri_point(ltri, b.b1, b.b2);
        Vec3 nl = v_normalize(tri_normal(ltri));
        Vec3 d = v_sub(y, p);
        float dist2 = v_length2(d);
        Vec3 wi = v_scale(d, fast_rsqrt(dist2));
        float cos_s = v_dot(ns, wi), cos_l = -v_dot(nl, wi);
        if (cos_s > 0.0f && cos_l > 0.0f && dist2 > 0.0f) {
            Material lmat = materials[tri_material[lprim]];
            float pdf_l = light_pdf_solid_angle(lights, dist2, cos_l);
            float pdf_b = pdf_cosine_hemisphere(cos_s);
            float k = power_heuristic(pdf_l, pdf_b) * cos_s * TIDE_INV_PI / pdf_l;
            Vec3 c = v_scale(v_mul(v_mul(tp, albedo), vec3(lmat.emit_r, lmat.emit_g, lmat.emit_b)), k);
            Vec3 target = offset_ray_origin(y, nl);
            ps_sh_org_x[slot] = org.x;
            ps_sh_org_y[slot] = org.y;
            ps_sh_org_z[slot] = org.z;
            ps_sh_dir_x[slot] = target.x - org.x;
            ps_sh_dir_y[slot] = target.y - org.y;
            ps_sh_dir_z[slot] = target.z - org.z;
            ps_sh_r[slot] = c.x;
            ps_sh_g[slot] = c.y;
            ps_sh_b[slot] = c.z;
            flags |= TIDE_PATH_SHADOW;
        }
    }

    // Continuation: cosine-weighted, so the weight f cos / pdf is the albedo. Russian roulette
    // from rr_depth on survives with the albedo's largest component.
    Rand4 rb = rand4(seed, pixel, sample, depth, TIDE_RNG_BSDF);
    Vec3 wl = sample_cosine_hemisphere(rb.a, rb.b);
    Vec3 wi = frame_to_world(frame_from_normal(ns), wl);
    tp = v_mul(tp, albedo);
    float q = depth + 1u >= rr_depth ? fmin(1.0f, v_max_component(albedo)) : 1.0f;
    if (rb.c < q && v_max_component(tp) > 0.0f) {
        tp = v_scale(tp, 1.0f / q);
        ps_org_x[slot] = org.x;
        ps_org_y[slot] = org.y;
        ps_org_z[slot] = org.z;
        ps_dir_x[slot] = wi.x;
        ps_dir_y[slot] = wi.y;
        ps_dir_z[slot] = wi.z;
        ps_tp_r[slot] = tp.x;
        ps_tp_g[slot] = tp.y;
        ps_tp_b[slot] = tp.z;
        ps_pdf_prev[slot] = pdf_cosine_hemisphere(wl.z);
        ps_depth[slot] = depth + 1u;
        flags |= TIDE_PATH_ALIVE;
    }
    ps_flags[slot] = flags;
}
