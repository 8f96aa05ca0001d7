// Scene data as the device sees it. Every struct is scalars only with explicit padding; the host
// static_asserts each size (host/scene/device_scene.h) so OpenCL and C++ agree on the layout.
#ifndef TIDE_SHARED_SCENE_TYPES_H
#define TIDE_SHARED_SCENE_TYPES_H
#include "compat.h"

// BRDF types. Each type present in a scene gets its own shade kernel.
#define TIDE_BRDF_LAMBERT 0u

// 32 bytes. Emission is one-sided: a triangle emits along its winding normal only.
typedef struct {
    float albedo_r, albedo_g, albedo_b;
    uint type;  // TIDE_BRDF_*
    float emit_r, emit_g, emit_b;
    uint pad;
} Material;

// Pinhole camera, 64 bytes. The ray through film point (s, t) in [0,1]^2 (s right, t down) has
// direction forward + (2s - 1) right + (1 - 2t) up; right and up are scaled by the half extents
// of the image plane at distance 1.
typedef struct {
    float pos_x, pos_y, pos_z;
    uint width;
    float fwd_x, fwd_y, fwd_z;
    uint height;
    float right_x, right_y, right_z;
    float up_x;
    float up_y, up_z;
    uint pad0, pad1;
} Camera;

// Lights: the emissive triangles, picked by the cumulative distribution light_cdf[] (ascending,
// last entry 1) over light_prim[] (triangle indices in leaf order). Uniform by area for now, so
// the density of a light point is 1 / total area.
typedef struct {
    uint count;       // number of emissive triangles
    float inv_area;   // 1 / total emissive area
    uint pad0, pad1;
} LightInfo;

// One film pixel, 64 bytes: exact 64-bit fixed-point sums, so adding samples in any order or
// split over any number of runs gives the same bits (DESIGN.md, Determinism).
#define TIDE_FILM_SUM_SCALE 16777216.0f   // 2^24: value units per radiance unit
#define TIDE_FILM_SQ_SCALE 1048576.0f     // 2^20: value units per squared radiance unit
#define TIDE_FILM_MAX_VALUE 262144.0f     // 2^18: per-sample clamp keeping squares in range
typedef struct {
    long sum_r, sum_g, sum_b;  // sum of radiance x TIDE_FILM_SUM_SCALE
    long sq_r, sq_g, sq_b;     // sum of radiance^2 x TIDE_FILM_SQ_SCALE
    long count;                // samples added
    long pad;
} FilmPixel;

// Queue counters, read by the host once per bounce. The first two are reset every bounce.
typedef struct {
    uint next_count;    // paths pushed to the next extension queue
    uint shadow_count;  // shadow rays pushed to the shadow queue
    uint nan_dropped;   // samples whose radiance was NaN or Inf (zeroed; cumulative)
    uint pad;
} Counters;
#endif
