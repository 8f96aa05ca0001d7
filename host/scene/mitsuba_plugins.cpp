#include "scene/mitsuba_plugins.h"

#include <set>

#include "scene/mitsuba_ignored.h"

namespace tide {
namespace {
// Parameters several plugins share.
const PluginParam kToWorld = {"to_world", "transform:<translate x=\"0.1\"/>"};
const PluginParam kFlip = {"flip_normals", "boolean:true"};
const PluginParam kFaceNormals = {"face_normals", "boolean:true"};
const PluginParam kNear = {"near_clip", "float:0.05"};
const PluginParam kFar = {"far_clip", "float:500"};
const PluginParam kFov = {"fov", "float:30"};
const PluginParam kFovAxis = {  // read with fov only, as Mitsuba
    "fov_axis", "xml:<float name=\"fov\" value=\"30\"/><string name=\"fov_axis\" value=\"y\"/>"};
const PluginParam kFocal = {"focal_length", "string:35mm"};
const PluginParam kIntIor = {"int_ior", "string:water"};
const PluginParam kExtIor = {"ext_ior", "float:1.0"};
const PluginParam kDistribution = {"distribution", "string:ggx"};
const PluginParam kMaterial = {"material", "string:Au"};
const PluginParam kEta = {"eta", "rgb:0.2, 0.9, 1.1"};
const PluginParam kK = {"k", "rgb:3.9, 2.4, 2.2"};
const PluginParam kHide = {"hide_emitters", "boolean:true"};
const PluginParam kSampleCount = {"sample_count", "integer:8"};
const PluginParam kSeed = {"seed", "integer:3"};
const PluginParam kFlipInvalid = {"flip_invalid_normals", "boolean:false"};
const PluginParam kShadowing = {"use_shadowing_function", "boolean:false"};

const std::vector<Plugin> kPlugins = {
    {"integrator",
     "path",
     "unlimited depth by default; Russian roulette from rr_depth (default 5), survival at most "
     "0.95",
     {{"max_depth", "integer:6"}, {"rr_depth", "integer:3"}, kHide}},
    {"integrator",
     "direct",
     "the path integrator stopped at depth 2 (its expectation); sample counts of at least 1 "
     "change the noise only",
     {kHide,
      {"shading_samples", "integer:2"},
      {"emitter_samples", "integer:2"},
      {"bsdf_samples", "integer:2"}}},

    {"integrator",
     "moment",
     "around one nested integrator: its image, and in an EXR its first and second moments per "
     "pixel (layers NAME and m2_NAME, RGB where Mitsuba writes XYZ)",
     {},
     "<integrator type=\"path\"/>"},
    {"integrator",
     "aov",
     "albedo, depth, position, uv, geo_normal, sh_normal, dp_du, dp_dv, duv_dx, duv_dy, "
     "shape_index and prim_index of the first hit as EXR layers (dp_du and the rest not on a "
     "disk or cylinder, with at most 15 real channels; duv_dx and duv_dy with a perspective "
     "sensor, scaled by 1 / sqrt(spp) as Mitsuba's); at most one nested integrator (the "
     "image), else a black image",
     {{"aovs", "string:dd:depth,nn:sh_normal"}}},

    {"sensor",
     "perspective",
     "without fov or focal_length: 50 mm on a 36 x 24 mm film",
     {kFov,
      kFovAxis,
      kFocal,
      {"principal_point_offset_x", "float:0.1"},
      {"principal_point_offset_y", "float:-0.1"},
      kToWorld,
      kNear,
      kFar}},
    {"sensor",
     "orthographic",
     "to_world's x scale is the image plane's half width",
     {kToWorld, kNear, kFar}},
    {"sensor",
     "thinlens",
     "aperture_radius required; focus_distance defaults to far_clip",
     {kFov,
      kFovAxis,
      kFocal,
      {"aperture_radius", "float:0.05"},
      {"focus_distance", "float:4"},
      kToWorld,
      kNear,
      kFar},
     "<float name=\"aperture_radius\" value=\"0.05\"/>"},
    {"film",
     "hdrfilm",
     "the image is the crop window; rays are those of the full film",
     {{"width", "integer:40"},
      {"height", "integer:30"},
      {"crop_offset_x",  // a window that fits the film (Mitsuba's rule)
       "xml:<integer name=\"crop_offset_x\" value=\"2\"/><integer name=\"crop_width\" "
       "value=\"16\"/>"},
      {"crop_offset_y",
       "xml:<integer name=\"crop_offset_y\" value=\"3\"/><integer name=\"crop_height\" "
       "value=\"12\"/>"},
      {"crop_width", "integer:16"},
      {"crop_height", "integer:12"}}},
    {"rfilter",
     "gaussian",
     "the default (stddev 0.5); sampled by importance, cut at 4 sigma",
     {{"stddev", "float:0.4"}}},
    {"rfilter", "box", "", {}},
    {"sampler", "independent", "", {kSampleCount, kSeed}},
    {"sampler", "stratified", "a warning: Tide draws independent samples", {kSampleCount, kSeed}},
    {"sampler", "multijitter", "a warning: Tide draws independent samples", {kSampleCount, kSeed}},
    {"sampler", "orthogonal", "a warning: Tide draws independent samples", {kSampleCount, kSeed}},
    {"sampler", "ldsampler", "a warning: Tide draws independent samples", {kSampleCount, kSeed}},

    {"shape",
     "obj",
     "normals and uv as in the file; without normals, Mitsuba's computed ones",
     {{"filename", "string:$scenes/obj-demo.obj"},
      {"flip_tex_coords", "boolean:false"},
      kToWorld,
      kFlip,
      kFaceNormals},
     "<string name=\"filename\" value=\"$scenes/obj-demo.obj\"/>"},
    {"shape",
     "ply",
     "binary or ASCII; vertex normals, uv, and float vertex and face colours (r, g, b or red, "
     "green, blue) for mesh_attribute",
     {{"filename", "string:$scenes/ply-demo.ply"}, kToWorld, kFlip, kFaceNormals},
     "<string name=\"filename\" value=\"$scenes/ply-demo.ply\"/>"},
    {"shape",
     "serialized",
     "Mitsuba's compressed meshes (versions 3 and 4)",
     {{"filename", "string:$assets/ico.serialized"},
      {"shape_index", "integer:1"},
      kToWorld,
      kFlip,
      kFaceNormals},
     "<string name=\"filename\" value=\"$assets/ico.serialized\"/>"},
    {"shape", "rectangle", "two triangles, Mitsuba's uv", {kToWorld, kFlip, kFaceNormals}},
    {"shape", "disk", "a 64-triangle fan, Mitsuba's uv", {kToWorld, kFlip, kFaceNormals}},
    {"shape", "cube", "twelve triangles, Mitsuba's uv", {kToWorld, kFlip, kFaceNormals}},
    {"shape",
     "cylinder",
     "an open tube as 512 triangles with analytic normals and Mitsuba's uv; to_world "
     "translates, rotates and scales uniformly",
     {{"p0", "point:0, 0, -0.5"},
      {"p1", "point:0, 1, 1"},
      {"radius", "float:0.3"},
      kToWorld,
      kFlip}},
    {"shape",
     "sphere",
     "analytic; to_world translates, rotates (the texture frame too) and scales uniformly",
     {{"center", "point:0, 0, 1"}, {"radius", "float:0.5"}, kToWorld, kFlip}},
    {"shape",
     "shapegroup",
     "shapes (with an id) for instances, not rendered themselves; no emitters and no nesting, "
     "as in Mitsuba",
     {},
     "<shape type=\"sphere\"/>"},
    {"shape",
     "instance",
     "a ref to a shapegroup, placed by an invertible to_world (any affine map: a sphere in a "
     "scaled instance is an ellipsoid); the group is stored once under its own BVH, which the "
     "instance's rays traverse in the group's space",
     {kToWorld},
     "<ref id=\"group\"/>"},

    {"bsdf", "diffuse", "", {{"reflectance", "texture:checkerboard"}}},
    {"bsdf",
     "conductor",
     "exact Fresnel of a named material or of eta and k; the default \"none\" is a mirror",
     {kMaterial, kEta, kK, {"specular_reflectance", "texture:checkerboard"}}},
    {"bsdf",
     "roughconductor",
     "beckmann (default) or ggx, isotropic or anisotropic; alpha, alpha_u, alpha_v a float or a "
     "texture (a bitmap's luminance)",
     {kDistribution,
      {"alpha", "float:0.2"},
      {"alpha_u", "float:0.1"},
      {"alpha_v", "texture:checkerboard"},
      kMaterial,
      kEta,
      kK}},
    {"bsdf", "dielectric", "indices as numbers or Mitsuba's names", {kIntIor, kExtIor}},
    {"bsdf", "thindielectric", "indices as numbers or Mitsuba's names", {kIntIor, kExtIor}},
    {"bsdf",
     "plastic",
     "with the coat's internal scattering, as Mitsuba",
     {{"diffuse_reflectance", "texture:checkerboard"},
      kIntIor,
      kExtIor,
      {"nonlinear", "boolean:true"}}},
    {"bsdf",
     "roughplastic",
     "isotropic, beckmann (default) or ggx, the rough coat tabulated as Mitsuba does",
     {{"diffuse_reflectance", "texture:checkerboard"},
      kIntIor,
      kExtIor,
      {"nonlinear", "boolean:true"},
      kDistribution,
      {"alpha", "float:0.2"}}},
    {"bsdf",
     "roughdielectric",
     "beckmann (default) or ggx, isotropic or anisotropic, alpha a float or a texture; "
     "sample_visible changes the noise only",
     {kIntIor,
      kExtIor,
      kDistribution,
      {"alpha", "texture:checkerboard"},
      {"alpha_u", "float:0.1"},
      {"alpha_v", "float:0.3"},
      {"sample_visible", "boolean:false"},
      {"specular_reflectance", "texture:checkerboard"},
      {"specular_transmittance", "texture:checkerboard"}}},
    {"bsdf",
     "principled",
     "every lobe of Mitsuba's (sheen, clearcoat, flatness, spec_trans); float parameters as "
     "constants in [0, 1], base_color textured or not",
     {{"base_color", "texture:checkerboard"},
      {"roughness", "float:0.3"},
      {"anisotropic", "float:0.5"},
      {"metallic", "float:0.7"},
      {"spec_trans", "float:0.4"},
      {"eta", "float:1.33"},
      {"specular", "float:0.6"},
      {"spec_tint", "float:0.4"},
      {"sheen", "float:0.3"},
      {"sheen_tint", "float:0.2"},
      {"flatness", "float:0.5"},
      {"clearcoat", "float:0.6"},
      {"clearcoat_gloss", "float:0.3"},
      {"main_specular_sampling_rate", "float:0.5"},
      {"clearcoat_sampling_rate", "float:2"},
      {"diffuse_reflectance_sampling_rate", "float:0.5"}}},
    {"bsdf",
     "principledthin",
     "every lobe of Mitsuba's (diff_trans, sheen, flatness, spec_trans); float parameters as "
     "constants, base_color textured or not",
     {{"base_color", "texture:checkerboard"},
      {"roughness", "float:0.3"},
      {"anisotropic", "float:0.5"},
      {"spec_trans", "float:0.4"},
      {"eta", "float:1.33"},
      {"spec_tint", "float:0.4"},
      {"sheen", "float:0.3"},
      {"sheen_tint", "float:0.2"},
      {"flatness", "float:0.5"},
      {"diff_trans", "float:1.2"},
      {"specular_reflectance_sampling_rate", "float:0.5"},
      {"specular_transmittance_sampling_rate", "float:2"},
      {"diffuse_transmittance_sampling_rate", "float:0.5"},
      {"diffuse_reflectance_sampling_rate", "float:0.5"}}},
    {"bsdf",
     "twosided",
     "one nested opaque bsdf on both sides (bare, Mitsuba's opaque BSDFs are black from behind), "
     "or two, the first in front and the second behind (on a shape, not inside another bsdf)",
     {},
     "<bsdf type=\"diffuse\"/>"},
    {"bsdf",
     "null",
     "never scatters: rays go through it, shadow rays do not (as in Mitsuba); a crossing counts "
     "toward max_depth",
     {}},
    {"bsdf",
     "mask",
     "one nested bsdf, a normalmap or bumpmap too (not null or mask); opacity a float or a "
     "texture (bitmap: luminance)",
     {{"opacity", "texture:checkerboard"}},
     "<bsdf type=\"diffuse\"/>"},
    {"bsdf",
     "blendbsdf",
     "two nested bsdfs, blends too (not a twosided with two bsdfs; not inside a normalmap or "
     "bumpmap; not a delta lobe, as a conductor's, a dielectric's or a plastic's, beside a smooth "
     "one, where Mitsuba's estimator has another mean); weight, of the second, a float in [0, 1] "
     "or a texture (bitmap: luminance); one component is chosen per hit",
     {{"weight", "texture:checkerboard"}},
     "<float name=\"weight\" value=\"0.3\"/><bsdf type=\"diffuse\"/><bsdf "
     "type=\"roughconductor\"/>"},
    {"bsdf",
     "normalmap",
     "one nested opaque bsdf (inside or around twosided); the texture's 2 rgb - 1 is the "
     "normal in the shading frame (say raw for an 8-bit image)",
     {{"normalmap", "xml:<texture type=\"bitmap\" name=\"normalmap\"/>"}, kFlipInvalid, kShadowing},
     "<bsdf type=\"diffuse\"/><texture type=\"bitmap\" name=\"normalmap\"><string "
     "name=\"filename\" value=\"$scenes/textures/tiles.png\"/><boolean name=\"raw\" "
     "value=\"true\"/></texture>"},
    {"bsdf",
     "bumpmap",
     "one nested opaque bsdf and one nested bitmap of heights (any name): the gradient of its "
     "bilinear interpolation, as Mitsuba's",
     {{"scale", "float:0.5"}, kFlipInvalid, kShadowing},
     "<bsdf type=\"diffuse\"/><texture type=\"bitmap\" name=\"height\"><string "
     "name=\"filename\" value=\"$scenes/textures/tiles.png\"/></texture>"},
    {"bsdf",
     "phong",
     "Tide's own (not Mitsuba's): the modified Phong model",
     {{"diffuse_reflectance", "texture:checkerboard"},
      {"specular_reflectance", "texture:checkerboard"},
      {"exponent", "float:20"}}},
    {"bsdf",
     "blinnphong",
     "Tide's own (not Mitsuba's): Blinn-Phong with a metal's Fresnel",
     {kMaterial, {"exponent", "float:40"}}},

    {"texture",
     "bitmap",
     "in reflectance slots: diffuse and plastic kd, phong and conductor ks, and as a mask's "
     "opacity, an area emitter's radiance or a spot's texture; wrap_mode repeat, mirror or "
     "clamp",
     {{"filename", "string:$scenes/textures/tiles.png"},
      {"raw", "boolean:true"},
      {"filter_type", "string:nearest"},
      {"wrap_mode", "string:clamp"},
      {"to_uv", "transform:<scale x=\"2\" y=\"3\"/>"}},
     "<string name=\"filename\" value=\"$scenes/textures/tiles.png\"/>"},
    {"texture",
     "mesh_attribute",
     "a PLY mesh's vertex_color (interpolated) or face_color, as a BSDF colour (not as a float "
     "parameter, a map or an emitter's)",
     {{"name", "string:face_color"}, {"scale", "float:0.5"}},
     "<string name=\"name\" value=\"vertex_color\"/>"},
    {"texture",
     "checkerboard",
     "",
     {{"color0", "rgb:0.1, 0.2, 0.3"},
      {"color1", "rgb:0.9"},
      {"to_uv", "transform:<scale x=\"2\" y=\"3\"/>"}}},

    {"emitter",
     "area",
     "inside a shape; one-sided (the winding's front); a textured radiance is sampled by area "
     "(spheres: by solid angle), the texture at the point's uv",
     {{"radiance", "texture:checkerboard"}}},
    {"emitter", "point", "", {{"position", "point:1, 2, 3"}, kToWorld, {"intensity", "rgb:5"}}},
    {"emitter",
     "spot",
     "to_world rotates, translates and scales uniformly; a texture (a nested bitmap or "
     "checkerboard) spans the cone, with cutoff_angle below 90",
     {kToWorld,
      {"intensity", "rgb:5"},
      {"cutoff_angle", "float:30"},
      {"beam_width", "float:10"},
      {"texture", "xml:<texture type=\"checkerboard\" name=\"texture\"/>"}}},
    {"emitter",
     "directional",
     "",
     {{"direction", "vector:0, -1, 0"}, kToWorld, {"irradiance", "rgb:2"}}},
    {"emitter",
     "projector",
     "a pinhole casting its irradiance (a constant or a texture) on the plane one unit ahead; "
     "to_world rotates, translates and scales uniformly",
     {{"irradiance", "texture:checkerboard"},
      {"scale", "float:2"},
      kFov,
      kFovAxis,
      kFocal,
      kToWorld}},
    {"emitter", "constant", "", {{"radiance", "spectrum:0.5"}}},
    {"emitter",
     "envmap",
     "a latitude-longitude image; to_world a rotation",
     {{"filename", "string:$scenes/textures/sky.exr"},
      {"scale", "float:0.5"},
      {"to_world", "transform:<rotate y=\"1\" angle=\"30\"/>"}},
     "<string name=\"filename\" value=\"$scenes/textures/sky.exr\"/>"},
};

const char* const kElements[] = {"integrator", "sensor", "film",    "rfilter", "sampler",
                                 "shape",      "bsdf",   "texture", "emitter"};
}  // namespace

const std::vector<Plugin>& mitsuba_plugins() {
    return kPlugins;
}

const Plugin* find_plugin(const std::string& element, const std::string& type) {
    for (const Plugin& p : kPlugins)
        if (element == p.element && type == p.type) return &p;
    return nullptr;
}

bool is_plugin_element(const std::string& element) {
    for (const char* e : kElements)
        if (element == e) return true;
    return false;
}

std::string plugin_types(const std::string& element) {
    std::string all;
    for (const Plugin& p : kPlugins)
        if (element == p.element) all += std::string(all.empty() ? "" : ", ") + p.type;
    return all;
}

std::string example_xml(const PluginParam& p) {
    std::string ex = p.example;
    size_t colon = ex.find(':');
    std::string kind = ex.substr(0, colon), value = ex.substr(colon + 1);
    std::string name = std::string("name=\"") + p.name + "\"";
    if (kind == "xml") return value;
    if (kind == "transform") return "<transform " + name + ">" + value + "</transform>";
    if (kind == "texture") return "<texture type=\"" + value + "\" " + name + "/>";
    return "<" + kind + " " + name + " value=\"" + value + "\"/>";
}

std::string plugins_markdown() {
    std::string out;
    for (const char* e : kElements) {
        out += std::string(out.empty() ? "" : "\n") + "| `<" + std::string(e) +
               ">` | parameters | notes |\n|---|---|---|\n";
        for (const Plugin& p : kPlugins) {
            if (std::string(e) != p.element) continue;
            std::string params;
            for (const PluginParam& q : p.params) {
                std::string ex = q.example;
                bool tex = ex.compare(0, 8, "texture:") == 0;
                params += std::string(params.empty() ? "" : ", ") + "`" + q.name + "`" +
                          (tex ? " (or a texture)" : "");
            }
            out += std::string("| `") + p.type + "` | " + (params.empty() ? "-" : params) + " | " +
                   p.note + " |\n";
        }
    }
    out += "\nRead past with a warning, since they cannot change the image:";
    std::string sep = " ";
    for (const IgnoredProperty& p : ignored_properties()) {
        out += sep + "`" + p.element + "." + p.property + "`";
        sep = ", ";
    }
    return out + ".\n";
}
}  // namespace tide
