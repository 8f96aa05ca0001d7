// extend_path: the closest hit of one path's ray, the body of the extend stage
// (kernels/extend.cl) and of every megakernel bounce (kernels/megakernel.cl).
// Reads the org/dir of `slot`; writes its hit_t, hit_prim, hit_mat, and for hits the point,
// the unit geometric normal (winding order; outwards for spheres, inwards with flip_normals),
// the unit shading normal (interpolated vertex normals with TIDE_SHADING_NORMALS, else the
// geometric one), the material (TIDE_TWO_BSDFS: the back's on a back face; TIDE_BLEND: the
// component of a blend chosen for this hit, blend.h), the texture coordinates (with
// TIDE_TEXTURES), the mesh attribute (TIDE_MESH_ATTR) and, for normal and bump maps and
// anisotropic frames (the DPDU path-state group) and the aov's (TIDE_AOV_DP, aov_record.h),
// Mitsuba's dp/du and dp/dv (geometry.h, sphere.h). Traversal never vectorizes
// across work-items, so the primitive's data is read here, keeping the shade kernels free of
// vertex loads. OpenCL only: the path state is kernel parameters.
#ifndef TIDE_SHARED_EXTEND_PATH_H
#define TIDE_SHARED_EXTEND_PATH_H
#include "blend.h"
#include "bvh.h"
#include "path_state.h"
#include "aov_record.h"  // the aov's dp_du and dp_dv (TIDE_AOV_DP)

// tri_uvs per primitive: its corners' (u, v), then with TIDE_MESH_ATTR their attribute colours
// (r, g, b each; host/scene/device_scene.cpp).
#ifdef TIDE_MESH_ATTR
#define TIDE_UV_STRIDE 15u
#else
#define TIDE_UV_STRIDE 6u
#endif

#ifdef __OPENCL_C_VERSION__
TIDE_FN void extend_path(TIDE_PS_PARAMS uint slot, __global const BvhNode* restrict nodes,
                         __global const Triangle* restrict tris,
                         __global const uint* restrict prim_info TIDE_INSTANCE_PARAM,
                         __global const float* restrict tri_normals,
                         __global const float* restrict tri_uvs TIDE_BLEND_PARAMS) {
    Vec3 org = vec3(ps_org_x[slot], ps_org_y[slot], ps_org_z[slot]);
    Vec3 dir = vec3(ps_dir_x[slot], ps_dir_y[slot], ps_dir_z[slot]);
    // Camera rays end at the far clip plane (ps_tmax, written by generate) where it cuts the
    // scene (the FAR_CLIP path-state group); later rays do not.
    real tmax = TIDE_INF;
#if TIDE_PS_HAS(FAR_CLIP)
    tmax = ps_depth[slot] == 0u ? ps_tmax[slot] : TIDE_INF;
#endif
    Hit h = bvh_trace(nodes, tris, prim_info TIDE_INSTANCE_ARG, org, dir, tmax, 0);
    ps_hit_t[slot] = h.t;
    ps_hit_prim[slot] = h.prim;
    // Misses get defined values too: shade computes on every lane and masks the results.
    Vec3 p = org, ng = vec3(RL(0.0), RL(0.0), RL(1.0)), ns = ng;
    real u = RL(0.0), v = RL(0.0);
#ifdef TIDE_MESH_ATTR
    Vec3 attr = vec3(RL(0.0), RL(0.0), RL(0.0));
#endif
#if TIDE_PS_HAS(DPDU) || defined(TIDE_AOV_DP)
    Vec3 dpdu = vec3(RL(1.0), RL(0.0), RL(0.0)), dpdv = vec3(RL(0.0), RL(1.0), RL(0.0));
#endif
    uint info = 0u;
    if (h.prim != TIDE_NO_HIT) {
        info = prim_info[h.prim];
        Vec3 ray_o = org, ray_d = dir;  // in the space of the primitive
#ifdef TIDE_INSTANCES
        __global const Instance* in = instances + (h.inst != TIDE_NO_INSTANCE ? h.inst : 0u);
        if (h.inst != TIDE_NO_INSTANCE) {
            ray_o = xform_point(in->to_group, org);
            ray_d = xform_vector(in->to_group, dir);
        }
#endif
        Triangle tri = load_triangle(tris, h.prim);
        real b0 = RL(1.0) - h.b1 - h.b2;
        p = tri_point(tri, h.b1, h.b2);
        ng = v_normalize(tri_normal(tri));
        ns = ng;
#ifdef TIDE_SHADING_NORMALS
        uint k = 9u * h.prim;
        Vec3 n0 = vec3(tri_normals[k], tri_normals[k + 1u], tri_normals[k + 2u]);
        Vec3 n1 = vec3(tri_normals[k + 3u], tri_normals[k + 4u], tri_normals[k + 5u]);
        Vec3 n2 = vec3(tri_normals[k + 6u], tri_normals[k + 7u], tri_normals[k + 8u]);
        Vec3 nsum = v_add(v_scale(n0, b0), v_add(v_scale(n1, h.b1), v_scale(n2, h.b2)));
        real len2 = v_length2(nsum);
        ns = len2 > RL(1e-20) ? v_scale(nsum, fast_rsqrt(len2)) : ng;  // zero: no vertex normals
#endif
#ifdef TIDE_TEXTURES
        uint j = TIDE_UV_STRIDE * h.prim;
        u = b0 * tri_uvs[j] + h.b1 * tri_uvs[j + 2u] + h.b2 * tri_uvs[j + 4u];
        v = b0 * tri_uvs[j + 1u] + h.b1 * tri_uvs[j + 3u] + h.b2 * tri_uvs[j + 5u];
#endif
#ifdef TIDE_MESH_ATTR  // barycentric, as Mitsuba's vertex attributes (a face's: three equal)
        Vec3 a0 = vec3(tri_uvs[j + 6u], tri_uvs[j + 7u], tri_uvs[j + 8u]);
        Vec3 a1 = vec3(tri_uvs[j + 9u], tri_uvs[j + 10u], tri_uvs[j + 11u]);
        Vec3 a2 = vec3(tri_uvs[j + 12u], tri_uvs[j + 13u], tri_uvs[j + 14u]);
        attr = v_add(v_scale(a0, b0), v_add(v_scale(a1, h.b1), v_scale(a2, h.b2)));
#endif
#if (TIDE_PS_HAS(DPDU) || defined(TIDE_AOV_DP)) && defined(TIDE_TEXTURES)  // from its uvs
        tri_dp_duv(tri, tri_uvs[j], tri_uvs[j + 1u], tri_uvs[j + 2u], tri_uvs[j + 3u],
                   tri_uvs[j + 4u], tri_uvs[j + 5u], &dpdu, &dpdv);
#endif
#ifdef TIDE_SPHERES
        if ((info & TIDE_PRIM_SPHERE) != 0u) {
            Vec3 c = sphere_center(tri);
            p = sphere_point(c, tri.v1x, v_add(ray_o, v_scale(ray_d, h.t)));
            Vec3 out = v_scale(v_sub(p, c), RL(1.0) / tri.v1x);
            ng = v_scale(out, tri.v1y);
            ns = ng;
            Vec3 in_frame = out;
#ifdef TIDE_SPHERE_FRAMES  // the rotation of its texture frame, a unit quaternion
            in_frame = quat_rotate_inverse(tri.v1z, tri.v2x, tri.v2y, tri.v2z, out);
#endif
            u = sphere_u(in_frame);
            v = sphere_v(in_frame);
#if TIDE_PS_HAS(DPDU) || defined(TIDE_AOV_DP)
            sphere_dp_duv(in_frame, tri.v1x, &dpdu, &dpdv);
#ifdef TIDE_SPHERE_FRAMES  // from the sphere's frame: the inverse of the inverse rotation
            dpdu = quat_rotate_inverse(-tri.v1z, -tri.v2x, -tri.v2y, tri.v2z, dpdu);
            dpdv = quat_rotate_inverse(-tri.v1z, -tri.v2x, -tri.v2y, tri.v2z, dpdv);
#endif
#endif
        }
#endif
#ifdef TIDE_INSTANCES  // from the group's space into the world (Mitsuba's instance)
        if (h.inst != TIDE_NO_INSTANCE) {
            p = xform_point(in->to_world, p);
            ng = v_normalize(xform_normal(in->to_group, ng));
            ns = v_normalize(xform_normal(in->to_group, ns));
#if TIDE_PS_HAS(DPDU) || defined(TIDE_AOV_DP)
            dpdu = xform_vector(in->to_world, dpdu);
            dpdv = xform_vector(in->to_world, dpdv);
#endif
        }
#endif
    }
    uint mi = TIDE_PRIM_MATERIAL(info);
#ifdef TIDE_TWO_BSDFS  // Mitsuba's twosided with two BSDFs: the next material on the back
    Vec3 n_side = ng;  // the back: of the shading normal with Mitsuba's rule (shade_common.h)
#if defined(TIDE_SHADING_NORMALS) && !defined(TIDE_TIDE_NORMALS)
    n_side = ns;
#endif
    mi += (info & TIDE_PRIM_BACK) != 0u && v_dot(n_side, dir) > RL(0.0) ? 1u : 0u;
#endif
#ifdef TIDE_BLEND  // Mitsuba's blendbsdf: one component per hit (blend.h)
    mi = blend_component(materials, mat_count, TIDE_TEX_ARGS, mi, u, v, seed, ps_pixel[slot],
                         ps_sample[slot], ps_depth[slot]);
#endif
    ps_hit_mat[slot] = mi;
    ps_hit_px[slot] = p.x;
    ps_hit_py[slot] = p.y;
    ps_hit_pz[slot] = p.z;
    ps_hit_nx[slot] = ng.x;
    ps_hit_ny[slot] = ng.y;
    ps_hit_nz[slot] = ng.z;
#if TIDE_PS_HAS(SHADING_NORMALS)
    ps_hit_snx[slot] = ns.x;
    ps_hit_sny[slot] = ns.y;
    ps_hit_snz[slot] = ns.z;
#endif
#if TIDE_PS_HAS(UV)
    ps_hit_u[slot] = u;
    ps_hit_v[slot] = v;
#endif
#ifdef TIDE_MESH_ATTR
    ps_hit_attr_r[slot] = attr.x;
    ps_hit_attr_g[slot] = attr.y;
    ps_hit_attr_b[slot] = attr.z;
#endif
#if TIDE_PS_HAS(DPDU)
    ps_hit_dpdu_x[slot] = dpdu.x;
    ps_hit_dpdu_y[slot] = dpdu.y;
    ps_hit_dpdu_z[slot] = dpdu.z;
#endif
#if TIDE_PS_HAS(DPDV)
    ps_hit_dpdv_x[slot] = dpdv.x;
    ps_hit_dpdv_y[slot] = dpdv.y;
    ps_hit_dpdv_z[slot] = dpdv.z;
#endif
#ifdef TIDE_AOV_DP
    aov_record_dp(TIDE_PS_ARGS slot, h.prim != TIDE_NO_HIT, p, ng, dpdu, dpdv);
#endif
}
#endif
#endif
