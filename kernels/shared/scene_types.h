// Scene data as the device sees it. Every struct is scalars only with explicit padding; the host
// static_asserts each size (host/scene/device_scene.h) so OpenCL and C++ agree on the layout.
#ifndef TIDE_SHARED_SCENE_TYPES_H
#define TIDE_SHARED_SCENE_TYPES_H
#include "vec.h"

// Materials and lights are tables stored field-major ("SoA"): field f of item i is
// table[f * count + i]. The fields of one item are then never adjacent in memory, so clang's
// SLP vectorizer cannot pack them into <2 x float> operations, which would stop PoCL's
// vectorization across work-items ("instruction return type cannot be vectorized").
#define TIDE_SOA(table, count, field, i) ((table)[(field) * (count) + (i)])
TIDE_FN Vec3 soa_vec3(TIDE_GLOBAL const float* table, uint count, uint field, uint i) {
    return vec3(TIDE_SOA(table, count, field, i), TIDE_SOA(table, count, field + 1u, i),
                TIDE_SOA(table, count, field + 2u, i));
}

// Material table fields (float); see BrdfParams (brdf_common.h) for their meaning per model.
// A material's model and flags are in a separate uint array: type | flags << 8.
// Emission is one-sided: along the winding normal only.
#define TIDE_MAT_ALBEDO 0u       // kd: r, g, b
#define TIDE_MAT_EMIT 3u         // r, g, b: emitted radiance
#define TIDE_MAT_SPEC 6u         // ks: r, g, b
#define TIDE_MAT_ETA 9u          // conductor eta: r, g, b
#define TIDE_MAT_K 12u           // conductor k: r, g, b
#define TIDE_MAT_EXPONENT 15u    // Phong / Blinn-Phong exponent
#define TIDE_MAT_ALPHA 16u       // roughness ax, ay
#define TIDE_MAT_IOR 18u         // dielectric / coat index, inside over outside
#define TIDE_MAT_ALBEDO_TEX 19u  // texture replacing kd (an index as a float), -1: none
#define TIDE_MAT_SPEC_TEX 20u    // texture replacing ks, -1: none
#define TIDE_MAT_COAT 21u        // rough plastic: offset of its coat table in the material table
#define TIDE_MAT_OPACITY 22u     // null and mask (TIDE_MASK, mask.h): opacity, 1 for the others
#define TIDE_MAT_MASK_TEX 23u    // texture replacing the opacity (its r), -1: none
#define TIDE_MAT_MAP_TEX 24u     // normal or bump map: its texture (an index as a float), -1: none
#define TIDE_MAT_BUMP_SCALE 25u  // bump map: Mitsuba's scale of the height's gradient
#define TIDE_MAT_PRINCIPLED 26u  // principled: offset of its parameter table in the material table
#define TIDE_MAT_ALPHA_TEX 27u   // textures replacing ax, ay (their r; TIDE_ALPHA_TEX), -1: none
#define TIDE_MAT_BLEND 29u       // blendbsdf (TIDE_BLEND, blend.h): offset of its table, -1: none
#define TIDE_MAT_EMIT_TEX 30u    // texture replacing the emitted radiance (TIDE_EMIT_TEX), -1: none
#define TIDE_MAT_FIELDS 31u
// Rough plastics' coat tables (TIDE_COAT_TABLE_SIZE floats each, brdf_common.h) and principled
// materials' parameter tables (TIDE_PRN_TABLE_SIZE) and blends' tables (TIDE_BLEND_TABLE_SIZE)
// follow the fields of every material.
#define TIDE_MAT_TYPE_OF(word) ((word)&0xffu)
#define TIDE_MAT_FLAGS_OF(word) ((word) >> 8)

// Primitives: BVH leaves hold Triangle records; with TIDE_SPHERES some records are analytic
// spheres (centre in v0, radius in v1x, normal sign in v1y: -1 for flip_normals, the unit
// quaternion x, y, z, w of its texture frame's rotation in v1z, v2x, v2y, v2z). prim_info[i]
// of leaf-order primitive i is its material index, with TIDE_PRIM_SPHERE set for a sphere.
// With TIDE_INSTANCES a record of the top-level tree may stand for an instance (bvh.h): its
// prim_info is TIDE_PRIM_INSTANCE with the instance's index in place of the material.
#define TIDE_PRIM_SPHERE 0x80000000u
#define TIDE_PRIM_BACK 0x40000000u      // twosided with two BSDFs: back hits use material + 1
#define TIDE_PRIM_INSTANCE 0x20000000u  // an instance's record in the top-level tree
#define TIDE_PRIM_MATERIAL(info) ((info)&0x1fffffffu)
#define TIDE_NO_LIGHT 0xffffffffu  // prim_light[i] of a primitive that does not emit

// Light table fields (float), one row per light; what a row holds depends on its kind.
#define TIDE_LIGHT_TRIANGLE 0u  // an emissive triangle, sampled uniformly by area
#define TIDE_LIGHT_SPHERE 1u    // an emissive sphere, sampled by solid angle from outside
#define TIDE_LIGHT_POINT 2u     // a point light (a delta light: next-event estimation only)
#define TIDE_LIGHT_ENV 3u       // the environment: constant (uniform directions) or map (by texel)
#define TIDE_LIGHT_SPOT 4u      // a spot light: a point light with Mitsuba's cone falloff (delta)
#define TIDE_LIGHT_DIRECTIONAL 5u  // light from one direction at infinity, Mitsuba's (delta)
#define TIDE_LIGHT_PROJECTOR 6u    // Mitsuba's projector: a pinhole casting an image (delta)
#define TIDE_LIGHT_KIND_COUNT 7u
#define TIDE_LIGHT_KINDS_ALL 127u
// Contribution picking (lights.h) loops over every light at each shading point up to this
// many lights; above, the light BVH is used (host/render/wavefront.cpp chooses).
#define TIDE_MAX_CONTRIBUTION_LIGHTS 64u
#define TIDE_LIGHT_P 0u  // triangle v0, sphere centre, point, spot and projector position
#define TIDE_LIGHT_E1 \
    3u  // triangle v1 - v0; sphere: radius at E1, normal sign at E1 + 1;
        // spot: cos(cutoff), cos(beam width), cutoff in radians;
        // directional: the scene box's half size, P its centre (read
        // only for the light BVH's bounds); projector: its x axis over
        // 2 tan(half the x field of view)
#define TIDE_LIGHT_E2 \
    6u  // triangle v2 - v0; spot: 1 / (cutoff - beam width) at E2;
        // projector: its y axis over 2 tan(half the y field of view)
#define TIDE_LIGHT_N \
    9u  // triangle unit normal, the side it emits to; spot, projector: its axis;
        // directional: the direction light travels
#define TIDE_LIGHT_EMIT \
    12u                          // radiance r, g, b (point, spot: intensity; map: scale;
                                 // directional: irradiance)
#define TIDE_LIGHT_KIND 15u      // TIDE_LIGHT_* kind, as a float
#define TIDE_LIGHT_PICK 16u      // probability that light picking chooses this light
#define TIDE_LIGHT_INV_AREA 17u  // 1 / area (triangles, spheres); projector: its texture or -1
#define TIDE_LIGHT_UV \
    18u  // triangle: its vertices' uvs (u0, v0, u1, v1, u2, v2); sphere: the unit quaternion
         // x, y, z, w of its texture frame; spot: its x and y axes over -2 tan(cutoff)
#define TIDE_LIGHT_TEX \
    24u  // triangle, sphere: radiance texture (TIDE_EMIT_TEX); spot: its
         // projected texture (TIDE_SPOT_TEX); -1: none
#define TIDE_LIGHT_FIELDS 25u
// With TIDE_EMIT_SMOOTH (an emitting mesh with vertex normals, Mitsuba's shading-normal rule)
// the rows have 9 more fields: a triangle's vertex normals n0, n1, n2 (zeros where it has none).
#define TIDE_LIGHT_VN 25u
#define TIDE_LIGHT_FIELDS_SMOOTH 34u

// Textures: int fields in one field-major uint table, float fields in another.
#define TIDE_TEX_BITMAP 0u
#define TIDE_TEX_CHECKERBOARD 1u
#define TIDE_TEX_ATTRIBUTE 2u  // Mitsuba's mesh_attribute (TIDE_MESH_ATTR): the hit's, x COLOR0
#define TIDE_TEXI_KIND 0u
#define TIDE_TEXI_OFFSET 1u  // first float of the bitmap in the texel array (RGB, row-major)
#define TIDE_TEXI_WIDTH 2u
#define TIDE_TEXI_HEIGHT 3u
#define TIDE_TEXI_FLAGS 4u  // TIDE_TEX_F_*
#define TIDE_TEXI_FIELDS 5u
#define TIDE_TEX_F_NEAREST 1u
#define TIDE_TEX_F_CLAMP_U 2u  // clamp in u, else repeat (an environment map repeats in u only)
#define TIDE_TEX_F_CLAMP_V 4u
#define TIDE_TEX_F_MIRROR 8u  // mirror in u and v (Mitsuba's wrap_mode mirror; TIDE_TEX_MIRROR)
#define TIDE_TEXF_COLOR0 0u   // checkerboard colours
#define TIDE_TEXF_COLOR1 3u
#define TIDE_TEXF_UV 6u  // to_uv: u' = m0 u + m1 v + m2, v' = m3 u + m4 v + m5
#define TIDE_TEXF_FIELDS 12u

// Pinhole camera, 96 bytes. The ray through film point (s, t) in [0,1]^2 (s right, t down) has
// direction forward + (2s - 1) right + (1 - 2t) up; right and up are scaled by the half extents
// of the image plane at distance 1. Built with TIDE_ORTHOGRAPHIC, the rays are parallel to
// forward and start at pos + (2s - 1) right + (1 - 2t) up: right and up are the half extents of
// the image plane in world units. The image is the crop window (width x height pixels at
// crop_x, crop_y) of a film_width x film_height film: rays and random numbers are those of the
// full film, so a crop is bitwise a window of the full render (Mitsuba's crop_* of hdrfilm).
// near_clip and far_clip are distances along the forward axis (Mitsuba's near_clip, far_clip).
typedef struct {
    float pos_x, pos_y, pos_z;
    uint width;  // output image: the crop window
    float fwd_x, fwd_y, fwd_z;
    uint height;
    float right_x, right_y, right_z;
    float up_x;
    float up_y, up_z;
    float filter_stddev;  // Gaussian pixel filter (built with TIDE_FILTER_GAUSSIAN): sigma, pixels
    uint film_width;
    uint film_height;
    uint crop_x, crop_y;
    float near_clip, far_clip;  // 0 and TIDE_INF: no clipping
    // Mitsuba's principal_point_offset_x/y, in units of the film's width and height: film point
    // (s, t) gets the ray of (s + ppo_x, t + ppo_y) (as tested against Mitsuba's renders).
    float ppo_x, ppo_y;
    // Mitsuba's thinlens (built with TIDE_THIN_LENS): the aperture's radius and the focal
    // plane's distance along the view axis.
    float lens_radius, focus_distance;
    uint pad0, pad1, pad2;
} Camera;

// Lights: rows of the light table, picked by the cumulative distribution light_cdf[]
// (ascending, last entry 1). The environment, when there is one, is row env_light, and its
// map (env_tex >= 0) is looked up in direction world_to_map x d. 64 bytes.
typedef struct {
    uint count;            // rows of the light table
    uint env_light;        // row of the environment, TIDE_NO_LIGHT without one
    int env_tex;           // texture of the environment map, -1: constant
    float scene_diameter;  // shadow rays towards the environment are this long
    float env_m00, env_m01, env_m02;
    float env_m10, env_m11, env_m12;
    float env_m20, env_m21, env_m22;
    uint lbvh_count;  // nodes of the light BVH (kernels/shared/light_bvh.h)
    float pad1, pad2;
} LightInfo;

// One film pixel, 64 bytes: exact 64-bit fixed-point sums, so adding samples in any order or
// split over any number of runs gives the same bits (docs/architecture.md, The film).
#define TIDE_FILM_SUM_SCALE RL(16777216.0)  // 2^24: value units per radiance unit
#define TIDE_FILM_SQ_SCALE RL(1048576.0)    // 2^20: value units per squared radiance unit
#define TIDE_FILM_MAX_VALUE RL(262144.0)    // 2^18: per-sample clamp keeping squares in range
typedef struct {
    long sum_r, sum_g, sum_b;  // sum of radiance x TIDE_FILM_SUM_SCALE
    long sq_r, sq_g, sq_b;     // sum of radiance^2 x TIDE_FILM_SQ_SCALE
    long count;                // samples added
    long clamped;              // energy removed by the firefly clamp (channel mean) x SUM_SCALE
} FilmPixel;

// Queue counters, read by the host once per bounce. The first two are reset every bounce; the
// others are cumulative over the render: what each stage dropped for NaN or Inf, counted in the
// stage that produced it, and the samples the firefly clamp cut. 32 bytes.
typedef struct {
    uint next_count;      // paths pushed to the next extension queue
    uint shadow_count;    // shadow rays pushed to the shadow queue
    uint nan_accumulate;  // samples whose radiance reached accumulate as NaN or Inf (zeroed)
    uint nan_shade;       // samples a shade kernel ended at a NaN or Inf contribution,
                          // throughput or direction (flag TIDE_PATH_NAN, counted by accumulate)
    uint nan_connect;     // shadow contributions connect dropped: adding them gave NaN or Inf
    uint clamped;         // samples the firefly clamp cut (built with TIDE_CLAMP only)
    uint pad0, pad1;
} Counters;
#endif
