// The shade stage, instantiated once per BRDF type by the shade_<type>.cl files, which define
// TIDE_SHADE_KERNEL (the kernel name) and TIDE_SHADE_TYPE (a TIDE_BRDF_* constant), so every
// kernel is specialised to one model and its switches fold away.
//
// For every path in the extension queue whose material has this kernel's type: adds the
// MIS-weighted emission when the ray hit an emitter, prepares a next-event shadow ray to a
// light point (flag TIDE_PATH_SHADOW; not for delta-only models), samples the BRDF for the
// continuation and applies Russian roulette (flag TIDE_PATH_ALIVE). compact then turns the
// flags into queues. Paths of other types are left to their own kernel.
// Inputs: queue[0, n) of slots with their hit records. Outputs: flags, rad, org/dir, tp, sh_*.
//
// Straight-line code with one early exit and masked stores, so PoCL can vectorize the loop
// over work-items (more early returns become a switch the vectorizer rejects).

__kernel void TIDE_SHADE_KERNEL(TIDE_PS_PARAMS __global const uint* restrict queue, uint n,
                                __global const uint* restrict tri_material,
                                __global const uint* restrict mat_type,
                                __global const float* restrict materials, uint mat_count,
                                __global const float* restrict light_table,
                                __global const float* restrict light_cdf, LightInfo lights,
                                uint max_depth, uint rr_depth, uint seed) {
    uint i = get_global_id(0);
    if (i >= n) return;
    uint slot = queue[i];
    uint prim = ps_hit_prim[slot];
    int hit = prim != TIDE_NO_HIT;  // escaped rays end: no environment light yet
    uint mi = tri_material[hit ? prim : 0u];
    uint word = mat_type[mi];
    // Escaped paths belong to the kernel of the scene's lowest type (TIDE_MISS_TYPE, set by
    // the host), which ends them.
    if (hit ? TIDE_MAT_TYPE_OF(word) != TIDE_SHADE_TYPE : TIDE_SHADE_TYPE != TIDE_MISS_TYPE) return;
    BrdfParams m = material_params(materials, mat_count, word, mi);
    m.type = TIDE_SHADE_TYPE;
    uint depth = ps_depth[slot], pixel = ps_pixel[slot], sample = ps_sample[slot];
    uint prev_flags = ps_flags[slot];
    Vec3 le = soa_vec3(materials, mat_count, TIDE_MAT_EMIT, mi);
    Vec3 dir = vec3(ps_dir_x[slot], ps_dir_y[slot], ps_dir_z[slot]);
    Vec3 ng = vec3(ps_hit_nx[slot], ps_hit_ny[slot], ps_hit_nz[slot]);
    Vec3 p = vec3(ps_hit_px[slot], ps_hit_py[slot], ps_hit_pz[slot]);
    Vec3 tp = vec3(ps_tp_r[slot], ps_tp_g[slot], ps_tp_b[slot]);

    // Emission, one-sided along the winding normal. BRDF-sampled hits are weighted against
    // the chance that next-event estimation picked the same point (not after delta lobes).
    float cos_emit = -v_dot(ng, dir);
    float t = ps_hit_t[slot];
    int no_mis = depth == 0u || (prev_flags & TIDE_PATH_SPECULAR) != 0u;
    float w_emit = no_mis ? 1.0f
                          : power_heuristic(ps_pdf_prev[slot],
                                            light_pdf_solid_angle(lights, t * t, cos_emit));
    if (hit && cos_emit > 0.0f && v_max_component(le) > 0.0f) {
        ps_rad_r[slot] += tp.x * le.x * w_emit;
        ps_rad_g[slot] += tp.y * le.y * w_emit;
        ps_rad_b[slot] += tp.z * le.z * w_emit;
    }
    int bounce = hit && depth + 2u <= max_depth;  // a longer path may still reach the film

    // Shading frame: opaque models are two-sided (normal turned towards the viewer);
    // transmissive ones keep the winding normal, so wo.z < 0 means inside.
    Vec3 ns = brdf_is_transmissive(TIDE_SHADE_TYPE) ? ng : facing_normal(ng, dir);
    Frame frame = frame_from_normal(ns);
    Vec3 wo = frame_to_local(frame, v_neg(dir));
    Vec3 org = offset_ray_origin(p, ns);

    // Next-event estimation: a uniform point on a light picked by area.
    int shadow = 0;
    if (brdf_has_smooth_lobe(TIDE_SHADE_TYPE)) {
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
        float cos_l = -v_dot(nl, wi_l);
        float pdf_l = light_pdf_solid_angle(lights, dist2, cos_l);
        Vec3 wl = frame_to_local(frame, wi_l);
        Vec3 f = brdf_eval(m, wo, wl);  // includes the cosine at the shading point
        float pdf_b = brdf_pdf(m, wo, wl);
        shadow = bounce && lights.count > 0u && wl.z > 0.0f && cos_l > 0.0f && dist2 > 0.0f &&
                 v_max_component(f) > 0.0f;
        if (shadow) {
            float k = power_heuristic(pdf_l, pdf_b) / pdf_l;
            Vec3 c = v_scale(v_mul(v_mul(tp, f), soa_vec3(light_table, lc, TIDE_LIGHT_EMIT, li)), k);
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
        }
    }

    // Continuation: sample the BRDF. Russian roulette from rr_depth on survives with the
    // largest component of the sample weight (the albedo for Lambert, as in the lecture),
    // counting refraction's 1 / eta^2 out so glass does not end paths.
    Rand4 rb = rand4(seed, pixel, sample, depth, TIDE_RNG_BSDF);
    BrdfSample s = brdf_sample(m, wo, rb.a, rb.b, rb.c);
    Vec3 wi = frame_to_world(frame, s.wi);
    float q = depth + 1u >= rr_depth ? fmin(1.0f, v_max_component(s.weight) * s.eta * s.eta)
                                     : 1.0f;
    Vec3 tp_next = v_scale(v_mul(tp, s.weight), 1.0f / q);
    int alive = bounce && s.lobe != 0u && rb.d < q && v_max_component(tp_next) > 0.0f;
    if (alive) {
        Vec3 o = s.wi.z < 0.0f ? offset_ray_origin(p, v_neg(ns)) : org;  // leave on wi's side
        ps_org_x[slot] = o.x;
        ps_org_y[slot] = o.y;
        ps_org_z[slot] = o.z;
        ps_dir_x[slot] = wi.x;
        ps_dir_y[slot] = wi.y;
        ps_dir_z[slot] = wi.z;
        ps_tp_r[slot] = tp_next.x;
        ps_tp_g[slot] = tp_next.y;
        ps_tp_b[slot] = tp_next.z;
        ps_pdf_prev[slot] = s.pdf;
        ps_depth[slot] = depth + 1u;
    }
    uint specular = (s.lobe & TIDE_LOBE_DELTA) != 0u ? TIDE_PATH_SPECULAR : 0u;
    ps_flags[slot] =
        (alive ? TIDE_PATH_ALIVE | specular : 0u) | (shadow ? TIDE_PATH_SHADOW : 0u);
}
