// The path state, declared once. Each X(type, name, group, doc) entry becomes:
//  - in every stage kernel, a parameter `__global type* restrict ps_<name>` (TIDE_PS_PARAMS),
//    read and written as `ps_<name>[slot]` (not through a struct of pointers: Oclgrind's
//    uninitialized-value checker loses track of pointers copied through private structs);
//  - on the host, one device buffer per field, the setArg order and the bytes per path
//    (host/render/path_state.h).
// Fields are SoA columns indexed by the path's slot in the pool. Queues hold slot indices.
//
// A field exists only where its group is in TIDE_PS_GROUPS (a -D option the host derives from
// the scene and the integrator settings, path_state_groups in host/render/wavefront.cpp), so a
// path carries only what its scene needs. Kernels use a group's fields under TIDE_PS_HAS(group);
// the checks at the end of this file stop a build whose features need a group it lacks.
#ifndef TIDE_SHARED_PATH_STATE_H
#define TIDE_SHARED_PATH_STATE_H
#include "compat.h"

#define TIDE_PSG_ALWAYS 0u           // every build
#define TIDE_PSG_SHADING_NORMALS 1u  // TIDE_SHADING_NORMALS: the interpolated normal of a hit
#define TIDE_PSG_UV 2u               // TIDE_TEXTURES: texture coordinates of a hit
#define TIDE_PSG_MIS 4u              // the MIS estimator: the last direction's BRDF pdf
#define TIDE_PSG_PICK 8u             // MIS with contribution picking: the last vertex's pick
#define TIDE_PSG_CLAMP 16u           // TIDE_CLAMP: the energy the clamp removed
#define TIDE_PSG_NEE 32u             // next-event estimation: the shadow ray
#define TIDE_PSG_FAR_CLIP 64u        // camera rays end at the far clip, which cuts the scene
#define TIDE_PSG_DPDU 128u           // maps, anisotropy: the surface's dp/du at a hit
#define TIDE_PSG_DPDV 256u           // bump maps: the surface's dp/dv at a hit
#define TIDE_PSG_AOV 512u            // TIDE_AOV: the first hit's values (Mitsuba's aov, aov.h)
#define TIDE_PSG_ATTR 1024u          // TIDE_MESH_ATTR: a mesh attribute (vertex or face colour)
#define TIDE_PSG_ALL 2047u

#define TIDE_PATH_STATE(X)                                                                         \
    X(uint, pixel, ALWAYS, "full-film pixel (y * film_width + x), the key of its randoms")         \
    X(uint, sample, ALWAYS, "sample index within the pixel")                                       \
    X(uint, depth, ALWAYS, "bounces so far: 0 for the camera ray")                                 \
    X(uint, flags, ALWAYS, "TIDE_PATH_* bits")                                                     \
    X(real, org_x, ALWAYS, "origin of the ray to extend")                                          \
    X(real, org_y, ALWAYS, "")                                                                     \
    X(real, org_z, ALWAYS, "")                                                                     \
    X(real, dir_x, ALWAYS, "unit direction of the ray to extend")                                  \
    X(real, dir_y, ALWAYS, "")                                                                     \
    X(real, dir_z, ALWAYS, "")                                                                     \
    X(real, tp_r, ALWAYS, "throughput: product of BRDF x cos / pdf (and 1 / RR survival)")         \
    X(real, tp_g, ALWAYS, "")                                                                      \
    X(real, tp_b, ALWAYS, "")                                                                      \
    X(real, rad_r, ALWAYS, "radiance gathered so far")                                             \
    X(real, rad_g, ALWAYS, "")                                                                     \
    X(real, rad_b, ALWAYS, "")                                                                     \
    X(real, pdf_prev, MIS, "solid-angle pdf of the direction sampled at the last vertex")          \
    X(real, prev_nx, PICK, "shading normal at the last vertex (light-pick probability)")           \
    X(real, prev_ny, PICK, "")                                                                     \
    X(real, prev_nz, PICK, "")                                                                     \
    X(real, pick_sum, PICK, "sum of the light-pick weights at the last vertex")                    \
    X(real, clamped, CLAMP, "energy removed by the firefly clamp so far (channel mean)")           \
    X(real, tmax, FAR_CLIP, "generate: camera ray length to the far clip (extend, depth 0)")       \
    X(real, hit_t, ALWAYS, "extend: distance to the closest hit")                                  \
    X(uint, hit_prim, ALWAYS, "extend: primitive hit (leaf order), TIDE_NO_HIT on a miss")         \
    X(uint, hit_mat, ALWAYS, "extend: material of the primitive hit")                              \
    X(real, hit_px, ALWAYS, "extend: hit point, from the barycentrics")                            \
    X(real, hit_py, ALWAYS, "")                                                                    \
    X(real, hit_pz, ALWAYS, "")                                                                    \
    X(real, hit_nx, ALWAYS, "extend: unit geometric normal (winding order) of the primitive hit")  \
    X(real, hit_ny, ALWAYS, "")                                                                    \
    X(real, hit_nz, ALWAYS, "")                                                                    \
    X(real, hit_snx, SHADING_NORMALS, "extend: unit shading normal (interpolated vertex normals)") \
    X(real, hit_sny, SHADING_NORMALS, "")                                                          \
    X(real, hit_snz, SHADING_NORMALS, "")                                                          \
    X(real, hit_u, UV, "extend: texture coordinates of the hit point")                             \
    X(real, hit_v, UV, "")                                                                         \
    X(real, hit_attr_r, ATTR, "extend: the mesh attribute at the hit (mesh_attribute)")            \
    X(real, hit_attr_g, ATTR, "")                                                                  \
    X(real, hit_attr_b, ATTR, "")                                                                  \
    X(real, hit_dpdu_x, DPDU, "extend: dp/du of the hit (Mitsuba's: maps, anisotropic frames)")    \
    X(real, hit_dpdu_y, DPDU, "")                                                                  \
    X(real, hit_dpdu_z, DPDU, "")                                                                  \
    X(real, hit_dpdv_x, DPDV, "extend: dp/dv of the hit (bump maps)")                              \
    X(real, hit_dpdv_y, DPDV, "")                                                                  \
    X(real, hit_dpdv_z, DPDV, "")                                                                  \
    X(real, sh_org_x, NEE, "shadow ray origin (offset off the surface)")                           \
    X(real, sh_org_y, NEE, "")                                                                     \
    X(real, sh_org_z, NEE, "")                                                                     \
    X(real, sh_dir_x, NEE, "shadow ray: light point minus origin, unnormalized; tmax is 1")        \
    X(real, sh_dir_y, NEE, "")                                                                     \
    X(real, sh_dir_z, NEE, "")                                                                     \
    X(real, sh_r, NEE, "shadow ray: radiance it adds when unoccluded (MIS-weighted)")              \
    X(real, sh_g, NEE, "")                                                                         \
    X(real, sh_b, NEE, "")                                                                         \
    X(real, sh_clamped, CLAMP, "shadow ray: energy the clamp removed from its contribution")       \
    X(real, aov_t, AOV, "shade, depth 0: the first hit's distance from the ray origin, 0: miss")   \
    X(real, aov_px, AOV, "shade, depth 0: the first hit's point (0 on a miss, as all aov_*)")      \
    X(real, aov_py, AOV, "")                                                                       \
    X(real, aov_pz, AOV, "")                                                                       \
    X(real, aov_nx, AOV, "shade, depth 0: the first hit's geometric normal")                       \
    X(real, aov_ny, AOV, "")                                                                       \
    X(real, aov_nz, AOV, "")                                                                       \
    X(real, aov_snx, AOV, "shade, depth 0: the first hit's shading normal (interpolated)")         \
    X(real, aov_sny, AOV, "")                                                                      \
    X(real, aov_snz, AOV, "")                                                                      \
    X(real, aov_u, AOV, "shade, depth 0: the first hit's texture coordinates")                     \
    X(real, aov_v, AOV, "")                                                                        \
    X(real, aov_r, AOV, "shade, depth 0: the first hit's albedo (aov.h)")                          \
    X(real, aov_g, AOV, "")                                                                        \
    X(real, aov_b, AOV, "")                                                                        \
    X(uint, aov_prim, AOV, "shade, depth 0: the primitive of the first hit, TIDE_NO_HIT: miss")

#define TIDE_PATH_ALIVE 1u     // set by shade: continue with the ray in org/dir
#define TIDE_PATH_SHADOW 2u    // set by shade: trace the shadow ray in sh_*
#define TIDE_PATH_SPECULAR 4u  // set by shade: the continuation came from a delta lobe (no MIS)
#define TIDE_PATH_NAN 8u       // set by shade, kept to the end: a NaN/Inf ended the path there
#define TIDE_PATH_SEEN 16u     // TIDE_MASK_SEEN (mask.h): the sample counts; kept to the end
#define TIDE_PATH_IDLE 32u     // set by generate and regenerate: in the film, no sample left

#ifdef __OPENCL_C_VERSION__
#ifndef TIDE_PS_GROUPS
#define TIDE_PS_GROUPS TIDE_PSG_ALL
#endif
#define TIDE_PS_HAS(group) ((TIDE_PS_GROUPS & TIDE_PSG_##group) != 0u)
// TIDE_PS_KEEP_<group>(...): its arguments where the group is present, nothing elsewhere.
#define TIDE_PS_KEEP_ALWAYS(...) __VA_ARGS__
#define TIDE_PS_KEEP(...) __VA_ARGS__
#define TIDE_PS_DROP(...)
#if TIDE_PS_GROUPS & TIDE_PSG_SHADING_NORMALS
#define TIDE_PS_KEEP_SHADING_NORMALS TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_SHADING_NORMALS TIDE_PS_DROP
#endif
#if TIDE_PS_GROUPS & TIDE_PSG_UV
#define TIDE_PS_KEEP_UV TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_UV TIDE_PS_DROP
#endif
#if TIDE_PS_GROUPS & TIDE_PSG_MIS
#define TIDE_PS_KEEP_MIS TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_MIS TIDE_PS_DROP
#endif
#if TIDE_PS_GROUPS & TIDE_PSG_PICK
#define TIDE_PS_KEEP_PICK TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_PICK TIDE_PS_DROP
#endif
#if TIDE_PS_GROUPS & TIDE_PSG_CLAMP
#define TIDE_PS_KEEP_CLAMP TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_CLAMP TIDE_PS_DROP
#endif
#if TIDE_PS_GROUPS & TIDE_PSG_NEE
#define TIDE_PS_KEEP_NEE TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_NEE TIDE_PS_DROP
#endif
#if TIDE_PS_GROUPS & TIDE_PSG_FAR_CLIP
#define TIDE_PS_KEEP_FAR_CLIP TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_FAR_CLIP TIDE_PS_DROP
#endif
#if TIDE_PS_GROUPS & TIDE_PSG_DPDU
#define TIDE_PS_KEEP_DPDU TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_DPDU TIDE_PS_DROP
#endif
#if TIDE_PS_GROUPS & TIDE_PSG_DPDV
#define TIDE_PS_KEEP_DPDV TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_DPDV TIDE_PS_DROP
#endif
#if TIDE_PS_GROUPS & TIDE_PSG_AOV
#define TIDE_PS_KEEP_AOV TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_AOV TIDE_PS_DROP
#endif
#if TIDE_PS_GROUPS & TIDE_PSG_ATTR
#define TIDE_PS_KEEP_ATTR TIDE_PS_KEEP
#else
#define TIDE_PS_KEEP_ATTR TIDE_PS_DROP
#endif
#define TIDE_PS_PARAM(type, name, group, doc) \
    TIDE_PS_KEEP_##group(__global type* restrict ps_##name, )
// First parameters of every stage kernel: `__kernel void k(TIDE_PS_PARAMS int other, ...)`,
// and of the per-path stage functions (kernels/shared/*_path.h) that the stage kernels and the
// megakernel call: `f(TIDE_PS_ARGS slot, ...)` passes the pointers on.
#define TIDE_PS_PARAMS TIDE_PATH_STATE(TIDE_PS_PARAM)
#define TIDE_PS_ARG(type, name, group, doc) TIDE_PS_KEEP_##group(ps_##name, )
#define TIDE_PS_ARGS TIDE_PATH_STATE(TIDE_PS_ARG)

// A build whose features need a group the host left out is a host bug: stop it here.
#if defined(TIDE_SHADING_NORMALS) && !TIDE_PS_HAS(SHADING_NORMALS)
#error "TIDE_SHADING_NORMALS needs TIDE_PSG_SHADING_NORMALS in TIDE_PS_GROUPS"
#endif
#if defined(TIDE_TEXTURES) && !TIDE_PS_HAS(UV)
#error "TIDE_TEXTURES needs TIDE_PSG_UV in TIDE_PS_GROUPS"
#endif
#if defined(TIDE_CLAMP) && !TIDE_PS_HAS(CLAMP)
#error "TIDE_CLAMP needs TIDE_PSG_CLAMP in TIDE_PS_GROUPS"
#endif
#if defined(TIDE_ANISO_FRAME) && (!defined(TIDE_TEXTURES) || !TIDE_PS_HAS(DPDU))
#error "TIDE_ANISO_FRAME needs TIDE_TEXTURES and TIDE_PSG_DPDU in TIDE_PS_GROUPS"
#endif
// Mitsuba's normalmap and bumpmap (kernels/shared/perturb.h): TIDE_PERTURB is either.
#if defined(TIDE_NORMAL_MAP) || defined(TIDE_BUMP_MAP)
#define TIDE_PERTURB
#if !defined(TIDE_TEXTURES) || !TIDE_PS_HAS(DPDU)
#error "normal and bump maps need TIDE_TEXTURES and TIDE_PSG_DPDU in TIDE_PS_GROUPS"
#endif
#endif
#if defined(TIDE_BUMP_MAP) && !TIDE_PS_HAS(DPDV)
#error "TIDE_BUMP_MAP needs TIDE_PSG_DPDV in TIDE_PS_GROUPS"
#endif
#if defined(TIDE_MESH_ATTR) && (!defined(TIDE_TEXTURES) || !TIDE_PS_HAS(ATTR))
#error "TIDE_MESH_ATTR needs TIDE_TEXTURES and TIDE_PSG_ATTR in TIDE_PS_GROUPS"
#endif
#if defined(TIDE_AOV) && !TIDE_PS_HAS(AOV)
#error "TIDE_AOV needs TIDE_PSG_AOV in TIDE_PS_GROUPS"
#endif
#endif
#endif
