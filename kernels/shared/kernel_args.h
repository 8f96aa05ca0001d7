// The stage kernels' shared arguments, declared once (docs/architecture.md, "Kernel
// arguments"). Each group is an X-macro of X(kind, type, name) entries:
//  - kind BUF: a read-only table, `__global const type* restrict name`;
//    kind PTR: the same without restrict (the light and texture tables, which the shared
//    functions also take as plain parameters); kind OUT: a written buffer,
//    `__global type* restrict name`; kind VAL: a value, `type name`.
//  - In the kernels, TIDE_KA_PARAMS(list) turns a kernel's list into parameters, each with a
//    leading comma (`__kernel void k(TIDE_PS_PARAMS uint n TIDE_KA_PARAMS(TIDE_KA_SHADE))`).
//  - On the host (host/render/kernel_args.h), one member per entry of the groups (a
//    cl::Buffer, or the value's type) and, per kernel list, a binder that sets the arguments
//    in list order.
// A kernel's list, list(X, IF), is its groups in order; IF(cond, groups) is a part present
// only with a feature: in the kernels (TIDE_KA_IF) cond `blend` is TIDE_BLEND, `aov` TIDE_AOV
// and `instanced` TIDE_INSTANCES, the part compiled in or not; on the host, the binder's flag
// of that name.
#ifndef TIDE_SHARED_KERNEL_ARGS_H
#define TIDE_SHARED_KERNEL_ARGS_H
#include "compat.h"

// The groups. Every name is in exactly one group (it is one host member).
// clang-format off
#define TIDE_KA_CAMERA(X) X(VAL, Camera, cam)
#define TIDE_KA_GEOMETRY(X)    /* the BVH and its primitives */ \
    X(BUF, BvhNode, nodes)                                      \
    X(BUF, Triangle, tris)                                      \
    X(BUF, uint, prim_info)
#define TIDE_KA_INSTANCES(X) X(BUF, Instance, instances) /* bvh.h, with TIDE_INSTANCES */
#define TIDE_KA_VERTEX(X)      /* vertex normals and uvs (host: zeros where absent) */ \
    X(BUF, float, tri_normals)                                                         \
    X(BUF, float, tri_uvs)
#define TIDE_KA_MATERIAL_KEYS(X) /* per primitive its light, per material its type word */ \
    X(BUF, uint, prim_light)                                                               \
    X(BUF, uint, mat_type)
#define TIDE_KA_MATERIAL_TABLE(X) \
    X(BUF, float, materials)      \
    X(VAL, uint, mat_count)
#define TIDE_KA_LIGHTS(X)      /* rows, static cdf, light BVH and trails */ \
    X(PTR, float, light_table)                                              \
    X(PTR, float, light_cdf)                                                \
    X(PTR, float, light_nodes)                                              \
    X(PTR, uint, light_trail)                                               \
    X(VAL, LightInfo, lights)
#define TIDE_KA_TEXTURES(X)    /* shared/texture.h */ \
    X(PTR, uint, tex_info)                            \
    X(PTR, float, tex_params)                         \
    X(PTR, float, texels)                             \
    X(VAL, uint, tex_count)                           \
    X(PTR, float, env_dist)
#define TIDE_KA_DEPTH(X)       \
    X(VAL, uint, max_depth)    \
    X(VAL, uint, rr_depth)
#define TIDE_KA_SEED(X) X(VAL, uint, seed)
#define TIDE_KA_COUNTERS(X) X(OUT, Counters, counters)
#define TIDE_KA_FILM(X) X(OUT, FilmPixel, film)
#define TIDE_KA_AOV(X)         /* shared/aov.h */ \
    X(BUF, uint, aov_ids)                         \
    X(OUT, long, aov_film)
#define TIDE_KA_SORT_KEY_MAP(X) /* the counting sort's keys (shared/sort.h) */ \
    X(BUF, uint, mat_key)                                                       \
    X(VAL, uint, miss_key)
#define TIDE_KA_SORT_KEY_COUNT(X) X(VAL, uint, key_count)
#define TIDE_KA_SORT_HIST(X) X(OUT, uint, sort_hist) /* keys x blocks */
#define TIDE_KA_SORT_TOTALS(X) X(OUT, uint, sort_totals)
#define TIDE_KA_SORT_OUT(X)    /* each key's first position, the sorted queue */ \
    X(BUF, uint, sort_offsets)                                                  \
    X(OUT, uint, sorted)
#define TIDE_KA_GROUPS(X)                                            \
    TIDE_KA_CAMERA(X) TIDE_KA_GEOMETRY(X) TIDE_KA_INSTANCES(X)       \
    TIDE_KA_VERTEX(X) TIDE_KA_MATERIAL_KEYS(X)                       \
    TIDE_KA_MATERIAL_TABLE(X) TIDE_KA_LIGHTS(X)                      \
    TIDE_KA_TEXTURES(X) TIDE_KA_DEPTH(X) TIDE_KA_SEED(X)             \
    TIDE_KA_COUNTERS(X) TIDE_KA_FILM(X) TIDE_KA_AOV(X)               \
    TIDE_KA_SORT_KEY_MAP(X) TIDE_KA_SORT_KEY_COUNT(X)                \
    TIDE_KA_SORT_HIST(X) TIDE_KA_SORT_TOTALS(X) TIDE_KA_SORT_OUT(X)

// What extend needs to choose a blend's component (shared/blend.h), after its geometry.
#define TIDE_KA_BLEND(X) TIDE_KA_MATERIAL_TABLE(X) TIDE_KA_TEXTURES(X) TIDE_KA_SEED(X)

// The kernels' lists: each kernel's arguments after the path state and its per-launch ones
// (queue and n; the wave as a PoolChunk, shared/pool.h, or the megakernel's wave start and
// npix), which the pipelines set themselves.
#define TIDE_KA_GENERATE(X, IF) TIDE_KA_CAMERA(X) TIDE_KA_SEED(X) TIDE_KA_COUNTERS(X)
#define TIDE_KA_EXTEND(X, IF) \
    TIDE_KA_GEOMETRY(X) IF(instanced, TIDE_KA_INSTANCES(X)) TIDE_KA_VERTEX(X) IF(blend, TIDE_KA_BLEND(X))
#define TIDE_KA_SHADE(X, IF)                           \
    TIDE_KA_MATERIAL_KEYS(X) TIDE_KA_MATERIAL_TABLE(X) \
    TIDE_KA_LIGHTS(X) TIDE_KA_TEXTURES(X)              \
    TIDE_KA_DEPTH(X) TIDE_KA_SEED(X)
#define TIDE_KA_CONNECT(X, IF) \
    TIDE_KA_GEOMETRY(X) IF(instanced, TIDE_KA_INSTANCES(X)) TIDE_KA_COUNTERS(X)
#define TIDE_KA_ACCUMULATE(X, IF) TIDE_KA_FILM(X) TIDE_KA_COUNTERS(X) IF(aov, TIDE_KA_AOV(X))
#define TIDE_KA_REGENERATE(X, IF) \
    TIDE_KA_CAMERA(X) TIDE_KA_SEED(X) TIDE_KA_FILM(X) TIDE_KA_COUNTERS(X) IF(aov, TIDE_KA_AOV(X))
// The material sort's kernels (sort_*.cl), after their queue, n and blocks.
#define TIDE_KA_SORT_COUNT(X, IF) \
    TIDE_KA_SORT_KEY_MAP(X) TIDE_KA_SORT_KEY_COUNT(X) TIDE_KA_SORT_HIST(X)
#define TIDE_KA_SORT_SCAN(X, IF) \
    TIDE_KA_SORT_HIST(X) TIDE_KA_SORT_KEY_COUNT(X) TIDE_KA_SORT_TOTALS(X)
#define TIDE_KA_SORT_SCATTER(X, IF) TIDE_KA_SORT_KEY_MAP(X) TIDE_KA_SORT_HIST(X) TIDE_KA_SORT_OUT(X)
#define TIDE_KA_MEGAKERNEL(X, IF)                                                    \
    TIDE_KA_CAMERA(X) TIDE_KA_GEOMETRY(X) IF(instanced, TIDE_KA_INSTANCES(X)) TIDE_KA_VERTEX(X) \
    TIDE_KA_MATERIAL_KEYS(X) TIDE_KA_MATERIAL_TABLE(X)      \
    TIDE_KA_LIGHTS(X) TIDE_KA_TEXTURES(X)                   \
    TIDE_KA_DEPTH(X) TIDE_KA_SEED(X) TIDE_KA_COUNTERS(X)
// clang-format on

// The kernels' side.
#ifdef TIDE_BLEND
#define TIDE_KA_IF_blend(...) __VA_ARGS__
#else
#define TIDE_KA_IF_blend(...)
#endif
#ifdef TIDE_AOV
#define TIDE_KA_IF_aov(...) __VA_ARGS__
#else
#define TIDE_KA_IF_aov(...)
#endif
#ifdef TIDE_INSTANCES
#define TIDE_KA_IF_instanced(...) __VA_ARGS__
#else
#define TIDE_KA_IF_instanced(...)
#endif
#define TIDE_KA_IF(cond, ...) TIDE_KA_IF_##cond(__VA_ARGS__)

#define TIDE_KA_PARAM_BUF(type, name) , TIDE_GLOBAL const type* restrict name
#define TIDE_KA_PARAM_PTR(type, name) , TIDE_GLOBAL const type* name
#define TIDE_KA_PARAM_OUT(type, name) , TIDE_GLOBAL type* restrict name
#define TIDE_KA_PARAM_VAL(type, name) , type name
#define TIDE_KA_PARAM(kind, type, name) TIDE_KA_PARAM_##kind(type, name)
// An entry's name, for passing a group on to a shared function (TIDE_BLEND_ARGS).
#define TIDE_KA_NAME(kind, type, name) , name
#define TIDE_KA_PARAMS(list) list(TIDE_KA_PARAM, TIDE_KA_IF)
// A list without its leading comma: the first parameters of a function.
#define TIDE_KA_TAIL(...) TIDE_KA_TAIL_(__VA_ARGS__)
#define TIDE_KA_TAIL_(empty, ...) __VA_ARGS__

// The light and texture tables as parameters and arguments of the shared functions.
#define TIDE_LIGHT_PARAMS TIDE_KA_TAIL(TIDE_KA_LIGHTS(TIDE_KA_PARAM))
#define TIDE_LIGHT_ARGS TIDE_KA_TAIL(TIDE_KA_LIGHTS(TIDE_KA_NAME))
#define TIDE_TEX_PARAMS TIDE_KA_TAIL(TIDE_KA_TEXTURES(TIDE_KA_PARAM))
#define TIDE_TEX_ARGS TIDE_KA_TAIL(TIDE_KA_TEXTURES(TIDE_KA_NAME))
#endif
