// The scene in device layout: BVH nodes and primitive records (triangles and analytic spheres)
// in leaf order with their material, light row, vertex normals and uvs, the material,
// texture and light tables, and the -D options the kernels need for the scene's features.
#pragma once
#include <CL/opencl.hpp>
#include <string>
#include <vector>

#include "bvh/bvh.h"
#include "scene/light_bvh.h"
#include "kernels/shared/material.h"
#include "kernels/shared/scene_types.h"
#include "scene/scene.h"

namespace tide {
static_assert(sizeof(Triangle) == 36, "Triangle layout differs between C++ and OpenCL");
static_assert(sizeof(BvhNode) == 32 * TIDE_BVH_WIDTH,
              "BvhNode layout differs between C++ and OpenCL");
static_assert(sizeof(Camera) == 112, "Camera layout differs between C++ and OpenCL");
static_assert(sizeof(LightInfo) == 64, "LightInfo layout differs between C++ and OpenCL");
static_assert(sizeof(FilmPixel) == 64, "FilmPixel layout differs between C++ and OpenCL");
static_assert(sizeof(Instance) == 112, "Instance layout differs between C++ and OpenCL");
static_assert(sizeof(Counters) == 32, "Counters layout differs between C++ and OpenCL");

// What the kernels are built for (docs/architecture.md: model only what a scene needs).
struct SceneFeatures {
    bool spheres = false;          // TIDE_SPHERES: analytic spheres among the primitives
    bool shading_normals = false;  // TIDE_SHADING_NORMALS: some triangle has vertex normals
    bool tide_normals = false;     // TIDE_TIDE_NORMALS (with shading normals): Tide's rule
    bool textures = false;         // TIDE_TEXTURES: some material or the environment has one
    bool environment = false;      // TIDE_ENVIRONMENT: escaped rays see light
    bool env_map = false;          // TIDE_ENV_MAP: the environment is a map
    bool gaussian_filter = false;  // TIDE_FILTER_GAUSSIAN
    uint32_t beckmann = 0;         // TIDE_BECKMANN: bit per BRDF type with a Beckmann material
    bool far_clip = false;         // the camera's far clip cuts the scene (TIDE_PSG_FAR_CLIP)
    bool hide_emitters = false;    // TIDE_HIDE_EMITTERS: no emission seen directly
    bool orthographic = false;     // TIDE_ORTHOGRAPHIC: parallel camera rays
    bool thin_lens = false;        // TIDE_THIN_LENS: camera rays from a lens aperture
    bool one_sided = false;        // TIDE_ONE_SIDED: some material is black from behind
    bool two_bsdfs = false;        // TIDE_TWO_BSDFS: some primitive has a BSDF per side
    bool alpha_tex = false;        // TIDE_ALPHA_TEX: some microfacet roughness is a texture
    bool tex_mirror = false;       // TIDE_TEX_MIRROR: some bitmap has wrap_mode mirror
    bool sphere_frames = false;    // TIDE_SPHERE_FRAMES: a rotated sphere in a textured scene
    bool mask = false;             // TIDE_MASK: a null or mask material (opacity below 1)
    bool mask_seen = false;        // TIDE_MASK_SEEN: with a mask, no visible environment
    bool mask_perturb = false;     // TIDE_MASK_PERTURB: a mask around a normal or bump map
    bool normal_map = false;       // TIDE_NORMAL_MAP: Mitsuba's normalmap (TIDE_PSG_DPDU)
    bool bump_map = false;         // TIDE_BUMP_MAP: Mitsuba's bumpmap (TIDE_PSG_DPDU, _DPDV)
    bool principled = false;       // TIDE_PRINCIPLED: Mitsuba's principled (its parameter table)
    bool emit_tex = false;         // TIDE_EMIT_TEX: an area emitter's radiance is a texture
    bool emit_smooth = false;      // TIDE_EMIT_SMOOTH: an emitting triangle has vertex normals
                                   // and Mitsuba's rule holds: its shading normal emits
    bool spot_tex = false;         // TIDE_SPOT_TEX: a spot projects a texture
    bool instances = false;        // TIDE_INSTANCES: a two-level BVH (Mitsuba's instances)
    bool aniso_frame = false;      // TIDE_ANISO_FRAME: anisotropic axes by dp/du (TIDE_PSG_DPDU)
    uint32_t light_kinds = 0;      // TIDE_LIGHT_KINDS: bit mask of TIDE_LIGHT_* kinds present
    bool aov = false;              // TIDE_AOV: Mitsuba's aov integrator (TIDE_PSG_AOV)
    // With the aov types dp_du or dp_dv: " -DTIDE_AOV_PACKED -DTIDE_AOV_AT_<TYPE>=k ...", the
    // first channel of each requested real type (kernels/shared/aov.h); empty otherwise.
    std::string aov_packed;
    // With duv_dx or duv_dy: the camera's ray differentials are needed, which render() adds to
    // aov_packed (aov_differential_options).
    bool aov_uv_partials = false;
    bool mesh_attr = false;  // TIDE_MESH_ATTR: a mesh_attribute texture (TIDE_PSG_ATTR)
    uint32_t blend = 0;      // TIDE_BLEND: blendbsdf's deepest nesting (0: no blend)
};

// The build options of the aov's duv_dx and duv_dy for this camera and samples per pixel
// (TIDE_AOV_DX_*, _DY_*, _FWD_*, TIDE_AOV_DIFF_SCALE: kernels/shared/aov_record.h).
std::string aov_differential_options(const Camera& cam, uint32_t spp);

struct DeviceScene {
    Bvh bvh;                           // bvh.tris: primitive records in leaf order
    std::vector<uint32_t> prim_info;   // leaf order: material | TIDE_PRIM_SPHERE
    std::vector<uint32_t> prim_light;  // leaf order: light row, TIDE_NO_LIGHT
    std::vector<float> tri_normals;    // leaf order, 9 floats (only with shading normals)
    std::vector<float> tri_uvs;     // leaf order, 6 floats (only with textures), + 9 with mesh_attr
    std::vector<uint32_t> aov_ids;  // leaf order: shape and primitive index (with aov)
    std::vector<float> materials;   // TIDE_MAT_FIELDS x material count, field-major
    std::vector<uint32_t> material_type;  // type | flags << 8, per material
    uint32_t material_count = 0;
    std::vector<uint32_t> brdf_types;  // the BRDF types present, ascending
    std::vector<uint32_t> tex_info;    // TIDE_TEXI_FIELDS x texture count, field-major
    std::vector<float> tex_params;     // TIDE_TEXF_FIELDS x texture count, field-major
    std::vector<float> texels;         // every bitmap, RGB
    std::vector<float> env_dist;       // environment map sampling (kernels/shared/lights.h)
    uint32_t texture_count = 0;
    std::vector<float> light_table;  // TIDE_LIGHT_FIELDS (_SMOOTH) x light count, field-major
    std::vector<float> light_cdf;    // light picking, last entry 1
    LightBvh light_bvh;              // over the finite lights, for picking among many
    LightInfo lights{};
    uint32_t lights_of_kind[TIDE_LIGHT_KIND_COUNT] = {};
    SceneFeatures features;
    double build_seconds = 0.0;  // BVH build time

    // -D options for this scene's features, or with `generic` for generic_features().
    std::string build_options(bool generic = false) const;
    // Every feature that only specializes code turned on (--kernels generic): the kernels then
    // handle any scene with this scene's environment, filter and light count.
    SceneFeatures generic_features() const;
    std::string feature_list() const;  // the features in words, for `tide info`
};

// Throws tide::Error for scenes the device cannot render (no primitives, bad indices).
// The static light-pick distribution is by power, or uniform with `uniform_pick`.
DeviceScene prepare_scene(const Scene& scene, bool uniform_pick = false);

// Whether an emitting triangle becomes a light: its area is positive and its inverse a finite
// float. A degenerate one is never hit, and sampling it would divide by zero.
bool triangle_can_emit(const Triangle& t);

// Packs material m into row i of a field-major material table of `count` rows (the layout of
// kernels/shared/scene_types.h), appends a rough plastic's coat table or a principled
// material's parameter table after the rows, and
// returns its type word (type | flags << 8).
uint32_t pack_material(const SceneMaterial& m, std::vector<float>& table, uint32_t count,
                       uint32_t i);
// The BRDF parameters a kernel reads for material m: its packed row through material_params.
// (Its coat table, for a rough plastic, is the cached one: it outlives the call.)
BrdfParams brdf_params(const SceneMaterial& m);
// A rough plastic's coat table (host/scene/rough_coat.h).
const std::vector<float>& coat_table(const SceneMaterial& m);
// Whether a BRDF type is Mitsuba's principled (opaque or transmissive) or principledthin.
bool is_principled(uint32_t type);
// A principled material's parameter table (TIDE_PRN_TABLE_SIZE floats), interned: it outlives
// the material.
const float* principled_table(const SceneMaterial& m);

struct SceneBuffers {
    cl::Buffer nodes, tris, prim_info, instances, prim_light, tri_normals, tri_uvs, material_type,
        materials, light_table, light_cdf, light_nodes, light_trail, tex_info, tex_params, texels,
        env_dist, aov_ids;
};
SceneBuffers upload_scene(const cl::Context& context, const DeviceScene& s);

// The vertex normals and uvs the extend kernel reads: the scene's, or zeros where generic
// kernels (which read both for every primitive) meet a scene without them; extend then keeps
// the geometric normal, and uv 0. New buffers beside b's, not over them: Oclgrind 21.10
// reports uninitialized values in shade otherwise (it seems to confuse released buffers'
// memory with later ones).
struct VertexAttributes {
    cl::Buffer normals, uvs;
};
VertexAttributes vertex_attributes(const cl::Context& context, const SceneBuffers& b,
                                   const DeviceScene& s, bool generic);
}  // namespace tide
