// Scene description on the host: triangles with a material each, and a camera. Built-in scenes
// come from builtin.cpp; load_scene() resolves a command-line SCENE argument.
#pragma once
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <string>
#include <vector>

#include "kernels/shared/geometry.h"
#include "kernels/shared/brdf_common.h"
#include "kernels/shared/scene_types.h"

namespace tide {
// A material: one BRDF model (TIDE_BRDF_*) with its parameters (see BrdfParams in
// kernels/shared/brdf_common.h), and optional emission.
struct SceneMaterial {
    std::string name;
    uint32_t type = TIDE_BRDF_LAMBERT;
    uint32_t flags = 0;        // TIDE_BRDF_F_*
    glm::vec3 albedo{0.0f};    // kd
    glm::vec3 emission{0.0f};  // radiance, emitted along the winding normal only
    // A texture (an index into Scene::textures, -1: none) replacing the radiance, looked up at
    // the emitting point's uv; emission then holds its largest value per channel.
    int32_t emission_tex = -1;
    glm::vec3 specular{0.0f};  // ks / F0 / tint
    glm::vec3 eta{1.0f}, k{0.0f};
    float exponent = 1.0f;
    float alpha_x = 0.1f, alpha_y = 0.1f;
    float ior = 1.5f;
    // Textures (indices into Scene::textures, -1: none) that replace albedo or specular,
    // looked up at the hit point's texture coordinates.
    int32_t albedo_tex = -1, specular_tex = -1;
    // Mitsuba's null and mask (kernels/shared/mask.h): the chance that a hit scatters, else
    // the path crosses the surface; a texture (its r channel) replaces it where >= 0.
    float opacity = 1.0f;
    int32_t opacity_tex = -1;
    // Mitsuba's normalmap or bumpmap around the BRDF (flags TIDE_BRDF_F_NORMAL_MAP, _BUMP_MAP):
    // the texture of tangent-space normals or of heights, and the bump map's scale.
    int32_t map_tex = -1;
    float bump_scale = 1.0f;
    // Mitsuba's twosided with two BSDFs: the material (an index into Scene::materials, this
    // one's + 1) that hits on the back of the winding normal use; -1: none.
    int32_t back = -1;
    // Mitsuba's principled: its parameter table (TIDE_PRN_*, kernels/shared/brdf_common.h).
    std::vector<float> principled;
    // Microfacet roughness textures (grey: their r channel) replacing alpha_x and alpha_y.
    int32_t alpha_x_tex = -1, alpha_y_tex = -1;
    // Mitsuba's blendbsdf (kernels/shared/blend.h): a material never shaded itself, whose hits
    // take its second component with probability blend_weight (blend_tex's grey value where
    // >= 0) and its first otherwise. The reader gives the two components in `blend`;
    // Scene::add_blend_components makes them materials of their own, at blend_index.
    std::vector<SceneMaterial> blend;
    float blend_weight = 0.5f;
    int32_t blend_tex = -1;
    int32_t blend_index[2] = {-1, -1};
    bool is_blend() const { return !blend.empty() || blend_index[0] >= 0; }
};

// Shading attributes of one triangle, parallel to Scene::triangles: vertex normals (all zero:
// shade with the geometric normal) and texture coordinates (by default the barycentric
// coordinates, as Mitsuba does for meshes without UVs).
struct TriangleShading {
    glm::vec3 n[3] = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
    glm::vec2 uv[3] = {glm::vec2(0.0f, 0.0f), glm::vec2(1.0f, 0.0f), glm::vec2(0.0f, 1.0f)};
    // The mesh attribute its material's mesh_attribute texture reads (Mitsuba's vertex_color
    // or face_color), per corner; zero where none is read.
    glm::vec3 attr[3] = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
};

// Triangles read from a mesh file (OBJ, PLY) with their shading attributes, in parallel arrays.
struct MeshData {
    std::vector<Triangle> triangles;
    std::vector<TriangleShading> shading;
    // The file's vertex of each corner, 3 per triangle (the same id: the same vertex), where
    // the format indexes its vertices; empty otherwise.
    std::vector<uint32_t> vertex_ids;
    // PLY colours, which Mitsuba's mesh_attribute reads: vertex_color per corner (3 per
    // triangle), face_color per triangle; empty where the file has none.
    std::vector<glm::vec3> vertex_color, face_color;
};

// An analytic sphere, intersected exactly. Its emission (the material's) faces outwards, or
// inwards with flip_normals. Texture coordinates as Mitsuba's: u = phi / 2 pi, v = theta / pi
// in the sphere's frame (z up).
struct SceneSphere {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
    uint32_t material = 0;
    bool flip_normals = false;
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // of its texture frame (TIDE_SPHERE_FRAMES)
    uint32_t shape_index = 0;                    // Mitsuba's aov shape_index (Scene::shape_of)
};

// Mitsuba's shapegroup: primitives stored once, in the group's own space, as ranges of
// Scene::triangles and Scene::spheres, which only instances place (docs/architecture.md,
// "Instances"); and an instance of one, placed by its to_world.
struct SceneGroup {
    uint32_t tri_begin = 0, tri_end = 0, sphere_begin = 0, sphere_end = 0;
};
struct SceneInstance {
    uint32_t group = 0;
    glm::mat4 to_world{1.0f};
};

// A point light radiating `intensity` (W/sr per channel) uniformly in all directions; with
// `spot`, Mitsuba's spot light: `intensity` along `axis` (unit), falling linearly in angle from
// the beam width to 0 at the cutoff (degrees).
// A spot's texture (an index into Scene::textures, -1: none) multiplies its intensity,
// projected over its cone in its frame (x_axis, y_axis, axis).
struct PointLight {
    glm::vec3 position{0.0f}, intensity{1.0f};
    bool spot = false;
    glm::vec3 axis{0.0f, 0.0f, 1.0f};
    float cutoff_degrees = 20.0f, beam_degrees = 15.0f;
    glm::vec3 x_axis{1.0f, 0.0f, 0.0f}, y_axis{0.0f, 1.0f, 0.0f};
    int32_t texture = -1;
};

// Mitsuba's projector: a pinhole at `position` looking along frame[2] (frame: unit x, y, z
// axes) that casts `irradiance` (a constant, or times texture `texture` when >= 0) onto the
// plane one unit in front of it, which spans 2 tan_x by 2 tan_y; `scale` multiplies it.
struct ProjectorLight {
    glm::vec3 position{0.0f}, irradiance{1.0f};
    glm::mat3 frame{1.0f};
    float tan_x = 1.0f, tan_y = 1.0f, scale = 1.0f;
    int32_t texture = -1;
};

// Mitsuba's directional emitter: `irradiance` (W/m^2 per channel, on a surface facing it)
// arriving from infinitely far along `direction` (unit: the way the light travels).
struct DirectionalLight {
    glm::vec3 direction{0.0f, 0.0f, 1.0f}, irradiance{1.0f};
};

// A texture: an RGB bitmap (linear values, row 0 at the top, v = 0 at the top as in Mitsuba)
// or a checkerboard of two colours with 2x2 squares over the unit uv square. to_uv maps the
// surface's uv before lookup (Mitsuba's to_uv; a 2D affine map as a 3x3 matrix).
struct SceneTexture {
    // MeshAttribute: Mitsuba's mesh_attribute, the shape's `attribute` (vertex_color or
    // face_color, TriangleShading::attr) times color0 (its scale).
    enum Kind { Bitmap, Checkerboard, MeshAttribute } kind = Bitmap;
    std::string attribute;
    std::string name;  // file name or id, for messages and `tide info`
    int width = 0, height = 0;
    std::vector<float> rgb;                // bitmap: width x height x 3, linear
    bool nearest = false;                  // bitmap filter: nearest, else bilinear
    bool clamp = false;                    // wrap mode: clamp, else repeat
    bool mirror = false;                   // wrap mode: mirror (TIDE_TEX_MIRROR)
    glm::vec3 color0{0.4f}, color1{0.2f};  // checkerboard
    glm::mat3 to_uv{1.0f};
};

// Light arriving from infinitely far: a constant radiance, or a latitude-longitude (equirect)
// map in Mitsuba's convention, radiance = scale x texel (linear RGB), with world-to-map
// rotation `to_world` (Mitsuba's envmap to_world; only its rotation is used).
struct SceneEnvironment {
    bool present = false;
    glm::vec3 radiance{0.0f};  // constant emitter (used when texture < 0)
    int32_t texture = -1;      // envmap: index into Scene::textures
    float scale = 1.0f;
    glm::mat4 to_world{1.0f};
};

// Mitsuba's aov integrator (docs/numerics.md, "The aov integrator"): EXR layers of the first
// hit's values beside the image. A layer NAME of type TYPE (albedo, depth, position, uv,
// geo_normal, sh_normal, dp_du, dp_dv, duv_dx, duv_dy, shape_index, prim_index) gets Mitsuba's
// channels (NAME.R, G, B; NAME.T; ...); with a nested integrator its image is also the layer
// NESTED.R, G, B, A.
struct AovLayer {
    std::string name, type;
};
struct AovIntegrator {
    bool on = false;               // the scene's integrator is an aov
    std::vector<AovLayer> layers;  // in the order of the aovs string
    bool nested = false;           // a nested integrator renders the image (else it is black)
    std::string nested_name;       // its name, or Mitsuba's for an unnamed one (_arg_0)
    bool alpha_one = false;        // its alpha is 1 everywhere (a visible environment), else hits
    bool present() const { return on; }
    // The aovs string as Mitsuba reads it ("NAME:TYPE,..."), the form the EXR metadata carries.
    std::string spec() const;
};
// Parses an aovs string; throws std::invalid_argument naming what is wrong.
std::vector<AovLayer> parse_aov_spec(const std::string& spec);
// The types parse_aov_spec accepts, for messages: "albedo, depth, ...".
std::string aov_types();
// Whether the layers' real-valued types are packed into the AOV sums' real channels (with
// dp_du, dp_dv, duv_dx or duv_dy: kernels/shared/aov.h), else each type has its fixed channels.
bool aov_packed(const std::vector<AovLayer>& layers);
// Whether the layers ask for duv_dx or duv_dy (the camera's ray differentials).
bool aov_uv_partials(const std::vector<AovLayer>& layers);
// The first channel of type's values in the AOV sums for these layers (-1: none).
int aov_first_channel(const std::vector<AovLayer>& layers, const std::string& type);

// Mitsuba's pixel filter when a film names none: a Gaussian of this sigma (pixels).
constexpr float kMitsubaFilterStddev = 0.5f;

struct CameraDesc {
    glm::vec3 position{0.0f}, target{0.0f, 0.0f, 1.0f}, up{0.0f, 1.0f, 0.0f};
    float vfov_deg = 40.0f;      // vertical field of view
    float filter_stddev = 0.0f;  // 0: box pixel filter; > 0: Gaussian sigma in pixels
    // Clip distances along the view direction (Mitsuba's near_clip, far_clip; its defaults are
    // 1e-2 and 1e4). 0 and infinity: nothing is clipped, the default for built-in and OBJ scenes.
    float near_clip = 0.0f, far_clip = INFINITY;
    // > 0: an orthographic camera (Mitsuba's orthographic) whose image plane is this many world
    // units wide on either side of its centre (the height follows the image's aspect ratio).
    float ortho_half_width = 0.0f;
    // Mitsuba's principal_point_offset_x/y (perspective): the principal point's offset from the
    // film's centre, in units of the film's width and height.
    float ppo_x = 0.0f, ppo_y = 0.0f;
    // > 0: Mitsuba's thinlens, rays from a disk of this radius through the point of the pinhole
    // ray on the focal plane at focus_distance along the view axis.
    float lens_radius = 0.0f, focus_distance = 0.0f;
    // The output image is this window of the film (Mitsuba's crop_offset_x/y, crop_width/height);
    // crop_width 0: the whole film.
    int crop_x = 0, crop_y = 0, crop_width = 0, crop_height = 0;
};

// How interpolated (shading) normals are used (kernels/shared/shade_common.h,
// docs/numerics.md "Mesh normals"): Mitsuba's rule, the shading frame alone, or Tide's, which
// falls back to the geometric normal where the viewer is below the shading horizon and keeps
// only directions on the geometric side. Only scenes with vertex normals differ.
enum class NormalRule { Mitsuba, Tide };

struct Scene {
    std::string name;
    std::vector<Triangle> triangles;
    std::vector<uint32_t> material_of;  // per triangle, index into materials
    std::vector<SceneMaterial> materials;
    std::vector<TriangleShading> shading;  // parallel to triangles
    std::vector<SceneSphere> spheres;
    std::vector<SceneGroup> groups;  // their primitives are not in the world themselves
    std::vector<SceneInstance> instances;
    std::vector<PointLight> point_lights;
    std::vector<DirectionalLight> directional_lights;
    std::vector<ProjectorLight> projectors;
    std::vector<SceneTexture> textures;
    SceneEnvironment environment;
    CameraDesc camera;
    int width = 512, height = 512;  // default resolution
    // Render settings a scene file may carry (0 or -1: not given); command-line options win.
    uint32_t spp = 0, max_depth = 0, rr_depth = 0;
    bool hide_emitters = false;  // Mitsuba's path integrator: emitters seen directly are black
    // Mitsuba's moment integrator around the scene's: the nested integrator's name, which names
    // the EXR layers of the first and second moments (render/image_io.h); "" without one.
    std::string moment;
    AovIntegrator aov;  // Mitsuba's aov integrator around the scene's, when present()
    // Per triangle (parallel to triangles, or empty: all 0): Mitsuba's shape_index (1, 2, ...
    // by shape element) and prim_index (the triangle in its mesh) of the aov integrator.
    std::vector<uint32_t> shape_of, prim_of;
    // Mitsuba's direct integrator: every sample counts, also where null and masked surfaces are
    // only crossed (its path integrator drops those: kernels/shared/mask.h).
    bool direct_integrator = false;
    int64_t seed = -1;
    // An OBJ or PLY file given as the whole scene: its camera is camera_for_mesh's, and with no
    // emitter of its own it may get a preview light (scene/preview.h).
    bool bare_mesh = false;
    // Tide's own scenes keep Tide's rule; the Mitsuba reader sets Mitsuba's (--shading-normals
    // overrides either).
    NormalRule normal_rule = NormalRule::Tide;

    uint32_t add_material(const SceneMaterial& m);
    // The components of the blends among materials[first...] (and theirs) appended as
    // materials, each with its blend's emission (a shape's emitter, whichever is chosen).
    void add_blend_components(uint32_t first);
    void add_triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, uint32_t mat,
                      const TriangleShading& shading = {});
    // Quad a-b-c-d (in order around its edge) as two triangles with the winding of a-b-c.
    void add_quad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
                  uint32_t mat);
};

// The axis-aligned bounding box of the triangles' vertices.
struct Bounds {
    glm::vec3 lo{INFINITY}, hi{-INFINITY};
};
Bounds mesh_bounds(const std::vector<Triangle>& triangles);

// A camera for formats without one (OBJ, PLY): in front of the triangles' bounding box (+z
// side, y up), looking at its centre, from 3 times the box's half diagonal (the box's bounding
// sphere fits the 40-degree vertical field of view).
CameraDesc camera_for_mesh(const std::vector<Triangle>& triangles);

// Pinhole camera for a width x height film, in the device layout; its image is desc's crop window.
// Throws tide::Error when the crop window does not fit the film (a --width or --height that
// differs from the scene's film).
Camera make_camera(const CameraDesc& desc, int width, int height);

// SCENE argument: a built-in name (see builtin_scene_names()) or a file (.obj, .ply: a grey
// Lambert mesh, or Mitsuba .xml with `defines` for its $name parameters). Throws tide::Error.
Scene load_scene(const std::string& spec, const std::map<std::string, std::string>& defines = {});
}  // namespace tide
