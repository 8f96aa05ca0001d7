// The path state, declared once. Each X(type, name, doc) entry becomes:
//  - in every stage kernel, a parameter `__global type* restrict ps_<name>` (TIDE_PS_PARAMS),
//    read and written as `ps_<name>[slot]` (not through a struct of pointers: Oclgrind's
//    uninitialized-value checker loses track of pointers copied through private structs);
//  - on the host, one device buffer per field, the setArg order and the bytes per path
//    (host/render/path_state.h).
// Fields are SoA columns indexed by the path's slot in the pool. Queues hold slot indices.
#ifndef TIDE_SHARED_PATH_STATE_H
#define TIDE_SHARED_PATH_STATE_H
#include "compat.h"

#define TIDE_PATH_STATE(X)                                                                 \
    X(uint, pixel, "full-film pixel (y * film_width + x), the key of its randoms")         \
    X(uint, sample, "sample index within the pixel")                                       \
    X(uint, depth, "bounces so far: 0 for the camera ray")                                 \
    X(uint, flags, "TIDE_PATH_* bits")                                                     \
    X(float, org_x, "origin of the ray to extend")                                         \
    X(float, org_y, "")                                                                    \
    X(float, org_z, "")                                                                    \
    X(float, dir_x, "unit direction of the ray to extend")                                 \
    X(float, dir_y, "")                                                                    \
    X(float, dir_z, "")                                                                    \
    X(float, tp_r, "throughput: product of BRDF x cos / pdf (and 1 / RR survival)")        \
    X(float, tp_g, "")                                                                     \
    X(float, tp_b, "")                                                                     \
    X(float, rad_r, "radiance gathered so far")                                            \
    X(float, rad_g, "")                                                                    \
    X(float, rad_b, "")                                                                    \
    X(float, pdf_prev, "solid-angle pdf of the direction sampled at the last vertex")      \
    X(float, prev_nx, "shading normal at the last vertex (light-pick probability)")        \
    X(float, prev_ny, "")                                                                  \
    X(float, prev_nz, "")                                                                  \
    X(float, pick_sum, "sum of the light-pick weights at the last vertex")                 \
    X(float, clamped, "energy removed by the firefly clamp so far (channel mean)")         \
    X(float, tmax, "generate: camera ray length to the far clip (extend, depth 0)")        \
    X(float, hit_t, "extend: distance to the closest hit")                                 \
    X(uint, hit_prim, "extend: primitive hit (leaf order), TIDE_NO_HIT on a miss")         \
    X(uint, hit_mat, "extend: material of the primitive hit")                              \
    X(float, hit_px, "extend: hit point, from the barycentrics")                           \
    X(float, hit_py, "")                                                                   \
    X(float, hit_pz, "")                                                                   \
    X(float, hit_nx, "extend: unit geometric normal (winding order) of the primitive hit") \
    X(float, hit_ny, "")                                                                   \
    X(float, hit_nz, "")                                                                   \
    X(float, hit_snx, "extend: unit shading normal (interpolated vertex normals)")         \
    X(float, hit_sny, "")                                                                  \
    X(float, hit_snz, "")                                                                  \
    X(float, hit_u, "extend: texture coordinates of the hit point")                        \
    X(float, hit_v, "")                                                                    \
    X(float, sh_org_x, "shadow ray origin (offset off the surface)")                       \
    X(float, sh_org_y, "")                                                                 \
    X(float, sh_org_z, "")                                                                 \
    X(float, sh_dir_x, "shadow ray: light point minus origin, unnormalized; tmax is 1")    \
    X(float, sh_dir_y, "")                                                                 \
    X(float, sh_dir_z, "")                                                                 \
    X(float, sh_r, "shadow ray: radiance it adds when unoccluded (MIS-weighted)")          \
    X(float, sh_g, "")                                                                     \
    X(float, sh_b, "")                                                                     \
    X(float, sh_clamped, "shadow ray: energy the clamp removed from its contribution")

#define TIDE_PATH_ALIVE 1u     // set by shade: continue with the ray in org/dir
#define TIDE_PATH_SHADOW 2u    // set by shade: trace the shadow ray in sh_*
#define TIDE_PATH_SPECULAR 4u  // set by shade: the continuation came from a delta lobe (no MIS)
#define TIDE_PATH_NAN 8u       // set by shade, kept to the end: a NaN/Inf ended the path there

#ifdef __OPENCL_C_VERSION__
#define TIDE_PS_PARAM(type, name, doc) __global type *restrict ps_##name,
// First parameters of every stage kernel: `__kernel void k(TIDE_PS_PARAMS int other, ...)`.
#define TIDE_PS_PARAMS TIDE_PATH_STATE(TIDE_PS_PARAM)
#endif
#endif
