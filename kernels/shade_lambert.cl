// shade_lambert: one bounce at Lambertian surfaces, for every path in the extension queue.
// Adds MIS-weighted emission when the ray hit an emitter, prepares a next-event shadow ray to a
// light point (flag TIDE_PATH_SHADOW), samples the cosine-weighted continuation and applies
// Russian roulette (flag TIDE_PATH_ALIVE). compact then turns the flags into queues.
// Inputs: queue[0, n) of slots with their hit records. Outputs: flags, rad, org/dir, tp, sh_*.
//
// Written as straight-line code with one exit and masked stores, so that PoCL vectorizes the
// loop over work-items (early returns become a switch the vectorizer rejects).
#include "shared/bvh.h"  // TIDE_NO_HIT
#include "shared/lights.h"
#include "shared/path_state.h"
#include "shared/rng.h"
#include "shared/sampling.h"

// Shading normal: the geometric normal turned towards the incoming ray (two-sided surfaces).
// A scale, not `c ? n : -n`: a select of whole Vec3s becomes a <2 x float> select (the x86-64
// ABI packs small structs), and vector-typed IR stops PoCL's work-item vectorizer.
TIDE_FN Vec3 facing_normal(Vec3 n, Vec3 dir) {
    return v_scale(n, v_dot(n, dir) < 0.0f ? 1.0f : -1.0f);
}

__kernel void shade_lambert(TIDE_PS_PARAMS __global const uint* restrict queue, uint n,
                            __global const uint* restrict tri_material,
                            __global const float* restrict materials, uint mat_count,
                            __global const float* restrict light_table,
                            __global const float* restrict light_cdf, LightInfo lights,
                            uint max_depth, uint rr_depth, uint seed) {
    uint i = get_global_id(0);
    if (i >= n) return;
    uint slot = queue[i];
    uint prim = ps_hit_prim[slot];
    int hit = prim != TIDE_NO_HIT;  // escaped rays end: no environment light yet
    prim = hit ? prim : 0u;
    uint depth = ps_depth[slot], pixel = ps_pixel[slot], sample = ps_sample[slot];
    uint mi = tri_material[prim];
    Vec3 albedo = soa_vec3(materials, mat_count, TIDE_MAT_ALBEDO, mi);
    Vec3 le = soa_vec3(materials, mat_count, TIDE_MAT_EMIT, mi);
    Vec3 dir = vec3(ps_dir_x[slot], ps_dir_y[slot], ps_dir_z[slot]);
    Vec3 ng = vec3(ps_hit_nx[slot], ps_hit_ny[slot], ps_hit_nz[slot]);
    Vec3 p = vec3(ps_hit_px[slot], ps_hit_py[slot], ps_hit_pz[slot]);
    Vec3 tp = vec3(ps_tp_r[slot], ps_tp_g[slot], ps_tp_b[slot]);

    // Emission, one-sided along the winding normal. BRDF-sampled hits are weighted against
    // the chance that next-event estimation picked the same point.
    float cos_emit = -v_dot(ng, dir);
    float t = ps_hit_t[slot];
    float w_emit = depth == 0u ? 1.0f
                               : power_heuristic(ps_pdf_prev[slot],
                                                 light_pdf_solid_angle(lights, t * t, cos_emit));
    if (hit && cos_emit > 0.0f && v_max_component(le) > 0.0f) {
        ps_rad_r[slot] += tp.x * le.x * w_emit;
        ps_rad_g[slot] += tp.y * le.y * w_emit;
        ps_rad_b[slot] += tp.z * le.z * w_emit;
    }
    int bounce = hit && depth + 2u <= max_depth;  // a longer path may still reach the film

    Vec3 ns = facing_normal(ng, dir);
    Vec3 org = offset_ray_origin(p, ns);

    // Next-event estimation: a uniform point on a light picked by area.
    Rand4 rl = rand4(seed, pixel, sample, depth, TIDE_RNG_LIGHT);
    uint li = light_pick(light_cdf, lights.count, rl.a), lc = lights.count;
    Bary b = sample_triangle_uniform(rl.b, rl.c);
    Vec3 y = v_add(soa_vec3(light_table, lc, TIDE_LIGHT_V0, li),
                   v_add(v_scale(soa_vec3(light_table, lc, TIDE_LIGHT_E1, li), b.b1),
                         v_scale(soa_vec3(light_table, lc, TIDE_LIGHT_E2, li), b.b2)));
    Vec3 nl = soa_vec3(light_table, lc, TIDE_LIGHT_N, li);
    Vec3 d = v_sub(y, p);
    float dist2 = v_length2(d);
    Vec3 wi_l = v_scale(d, fast_rsqrt(dist2));
    float cos_s = v_dot(ns, wi_l), cos_l = -v_dot(nl, wi_l);
    float pdf_l = light_pdf_solid_angle(lights, dist2, cos_l);
    int shadow = bounce && lights.count > 0u && cos_s > 0.0f && cos_l > 0.0f && dist2 > 0.0f;
    if (shadow) {
        float k =
            power_heuristic(pdf_l, pdf_cosine_hemisphere(cos_s)) * cos_s * TIDE_INV_PI / pdf_l;
        Vec3 target = offset_ray_origin(y, nl);
        ps_sh_org_x[slot] = org.x;
        ps_sh_org_y[slot] = org.y;
        ps_sh_org_z[slot] = org.z;
        ps_sh_dir_x[slot] = target.x - org.x;
        ps_sh_dir_y[slot] = target.y - org.y;
        ps_sh_dir_z[slot] = target.z - org.z;
        Vec3 c =
            v_scale(v_mul(v_mul(tp, albedo), soa_vec3(light_table, lc, TIDE_LIGHT_EMIT, li)), k);
        ps_sh_r[slot] = c.x;
        ps_sh_g[slot] = c.y;
        ps_sh_b[slot] = c.z;
    }

    // Continuation: cosine-weighted, so the weight f cos / pdf is the albedo. Russian roulette
    // from rr_depth on survives with the albedo's largest component.
    Rand4 rb = rand4(seed, pixel, sample, depth, TIDE_RNG_BSDF);
    Vec3 wl = sample_cosine_hemisphere(rb.a, rb.b);
    Vec3 wi = frame_to_world(frame_from_normal(ns), wl);
    float q = depth + 1u >= rr_depth ? fmin(1.0f, v_max_component(albedo)) : 1.0f;
    Vec3 tp_next = v_scale(v_mul(tp, albedo), 1.0f / q);
    int alive = bounce && rb.c < q && v_max_component(tp_next) > 0.0f;
    if (alive) {
        ps_org_x[slot] = org.x;
        ps_org_y[slot] = org.y;
        ps_org_z[slot] = org.z;
        ps_dir_x[slot] = wi.x;
        ps_dir_y[slot] = wi.y;
        ps_dir_z[slot] = wi.z;
        ps_tp_r[slot] = tp_next.x;
        ps_tp_g[slot] = tp_next.y;
        ps_tp_b[slot] = tp_next.z;
        ps_pdf_prev[slot] = pdf_cosine_hemisphere(wl.z);
        ps_depth[slot] = depth + 1u;
    }
    ps_flags[slot] = (alive ? TIDE_PATH_ALIVE : 0u) | (shadow ? TIDE_PATH_SHADOW : 0u);
}
