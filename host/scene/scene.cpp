#include "scene/scene.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>

#include "error.h"
#include "kernels/shared/aov.h"
#include "scene/builtin.h"
#include "scene/materials.h"
#include "scene/mitsuba_loader.h"
#include "scene/obj_loader.h"
#include "scene/ply_loader.h"

namespace tide {
uint32_t Scene::add_material(const SceneMaterial& m) {
    materials.push_back(m);
    return static_cast<uint32_t>(materials.size() - 1);
}

void Scene::add_blend_components(uint32_t first) {
    for (size_t i = first; i < materials.size(); ++i) {  // appended ones are visited in turn
        std::vector<SceneMaterial> parts = std::move(materials[i].blend);
        materials[i].blend.clear();
        for (size_t k = 0; k < parts.size(); ++k) {
            parts[k].emission = materials[i].emission;
            materials[i].blend_index[k] = static_cast<int32_t>(add_material(parts[k]));
        }
    }
}

void Scene::add_triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, uint32_t mat,
                         const TriangleShading& sh) {
    triangles.push_back(Triangle{a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z});
    material_of.push_back(mat);
    shading.push_back(sh);
}

void Scene::add_quad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
                     uint32_t mat) {
    add_triangle(a, b, c, mat);
    add_triangle(a, c, d, mat);
}

namespace {
const char* const kAovTypes[] = {"albedo",     "depth",     "position",    "uv",
                                 "geo_normal", "sh_normal", "dp_du",       "dp_dv",
                                 "duv_dx",     "duv_dy",    "shape_index", "prim_index"};
// Mitsuba's other types, which Tide does not write.
const char* const kAovRefused[] = {"boundary_test"};

// The real-valued types in the order of their channels in the AOV sums (kernels/shared/aov.h):
// the fixed layout's order, then the types that make the layout packed.
struct AovRealType {
    const char* type;
    uint32_t fixed_first;  // the first channel in the fixed layout (packed: none)
    uint32_t count;
};
constexpr AovRealType kAovRealTypes[] = {{"depth", TIDE_AOV_DEPTH, 1},
                                         {"position", TIDE_AOV_POSITION, 3},
                                         {"geo_normal", TIDE_AOV_GEO_NORMAL, 3},
                                         {"sh_normal", TIDE_AOV_SH_NORMAL, 3},
                                         {"uv", TIDE_AOV_UV, 2},
                                         {"albedo", TIDE_AOV_ALBEDO, 3},
                                         {"dp_du", TIDE_AOV_REAL_CHANNELS, 3},
                                         {"dp_dv", TIDE_AOV_REAL_CHANNELS, 3},
                                         {"duv_dx", TIDE_AOV_REAL_CHANNELS, 2},
                                         {"duv_dy", TIDE_AOV_REAL_CHANNELS, 2}};

bool aov_requested(const std::vector<AovLayer>& layers, const std::string& type) {
    for (const AovLayer& l : layers)
        if (l.type == type) return true;
    return false;
}
}  // namespace

bool aov_uv_partials(const std::vector<AovLayer>& layers) {
    return aov_requested(layers, "duv_dx") || aov_requested(layers, "duv_dy");
}

bool aov_packed(const std::vector<AovLayer>& layers) {
    return aov_requested(layers, "dp_du") || aov_requested(layers, "dp_dv") ||
           aov_uv_partials(layers);
}

int aov_first_channel(const std::vector<AovLayer>& layers, const std::string& type) {
    if (type == "shape_index") return TIDE_AOV_SHAPE;
    if (type == "prim_index") return TIDE_AOV_PRIM;
    const bool packed = aov_packed(layers);
    uint32_t next = 0;
    for (const AovRealType& t : kAovRealTypes) {
        if (!packed && t.fixed_first < TIDE_AOV_REAL_CHANNELS && type == t.type)
            return static_cast<int>(t.fixed_first);
        if (!packed || !aov_requested(layers, t.type)) continue;
        if (type == t.type) return static_cast<int>(next);
        next += t.count;
    }
    return -1;
}

std::string aov_types() {
    std::string s;
    for (const char* t : kAovTypes) s += (s.empty() ? "" : ", ") + std::string(t);
    return s;
}

std::vector<AovLayer> parse_aov_spec(const std::string& spec) {
    std::vector<AovLayer> layers;
    std::string item;
    // Items are separated by commas or white space, as Mitsuba tokenizes them.
    for (size_t i = 0; i <= spec.size(); ++i) {
        const char c = i < spec.size() ? spec[i] : ',';
        if (c != ',' && !std::isspace(static_cast<unsigned char>(c))) {
            item += c;
            continue;
        }
        if (item.empty()) continue;
        const size_t colon = item.find(':');
        if (colon == std::string::npos || colon == 0 || colon + 1 == item.size() ||
            item.find(':', colon + 1) != std::string::npos)
            throw std::invalid_argument("'" + item + "' is not a NAME:TYPE pair");
        AovLayer l{item.substr(0, colon), item.substr(colon + 1)};
        item.clear();
        for (const char* r : kAovRefused)
            if (l.type == r)
                throw std::invalid_argument("the AOV type '" + l.type +
                                            "' is not supported (Tide writes: " + aov_types() +
                                            ")");
        bool known = false;
        for (const char* k : kAovTypes) known = known || l.type == k;
        if (!known)
            throw std::invalid_argument("unknown AOV type '" + l.type +
                                        "' (Tide writes: " + aov_types() + ")");
        layers.push_back(l);
    }
    if (aov_packed(layers)) {  // the requested real types share the AOV sums' real channels
        uint32_t channels = 0;
        for (const AovRealType& t : kAovRealTypes)
            if (aov_requested(layers, t.type)) channels += t.count;
        if (channels > TIDE_AOV_REAL_CHANNELS)
            throw std::invalid_argument(
                "with dp_du, dp_dv, duv_dx or duv_dy the real-valued types may take at most " +
                std::to_string(TIDE_AOV_REAL_CHANNELS) + " channels (these take " +
                std::to_string(channels) +
                "; depth 1, uv, duv_dx and duv_dy 2 each, the others 3: leave some out)");
    }
    return layers;
}

std::string AovIntegrator::spec() const {
    std::string s;
    for (const AovLayer& l : layers) s += (s.empty() ? "" : ",") + l.name + ":" + l.type;
    return s;
}

Bounds mesh_bounds(const std::vector<Triangle>& triangles) {
    Bounds b;
    for (const Triangle& t : triangles)
        for (int k = 0; k < 3; ++k) {
            glm::vec3 v = glm::make_vec3(&t.v0x + 3 * k);
            b.lo = glm::min(b.lo, v);
            b.hi = glm::max(b.hi, v);
        }
    return b;
}

CameraDesc camera_for_mesh(const std::vector<Triangle>& triangles) {
    const Bounds b = mesh_bounds(triangles);
    glm::vec3 c = 0.5f * (b.lo + b.hi);
    float r = 0.5f * glm::length(b.hi - b.lo);
    CameraDesc cam;
    cam.vfov_deg = 40.0f;
    cam.target = c;
    cam.position = c + glm::vec3(0.0f, 0.25f * r, 3.0f * r);
    cam.up = glm::vec3(0, 1, 0);
    return cam;
}

namespace {
// A mesh file as a whole scene: grey Lambert 0.5, as OBJ faces without a material.
Scene mesh_scene(const std::string& path, MeshData mesh) {
    Scene s;
    s.name = std::filesystem::path(path).filename().string();
    uint32_t m = s.add_material(lambert("default", glm::vec3(0.5f)));
    s.triangles = std::move(mesh.triangles);
    s.shading = std::move(mesh.shading);
    s.material_of.assign(s.triangles.size(), m);
    s.camera = camera_for_mesh(s.triangles);
    return s;
}
}  // namespace

Camera make_camera(const CameraDesc& desc, int width, int height) {
    glm::vec3 fwd = glm::normalize(desc.target - desc.position);
    glm::vec3 right = glm::normalize(glm::cross(fwd, desc.up));
    glm::vec3 up = glm::cross(right, fwd);
    float aspect = static_cast<float>(width) / static_cast<float>(height);
    float half_h = desc.ortho_half_width > 0.0f ? desc.ortho_half_width / aspect
                                                : std::tan(glm::radians(desc.vfov_deg) * 0.5f);
    float half_w = desc.ortho_half_width > 0.0f ? desc.ortho_half_width : half_h * aspect;
    right *= half_w;
    up *= half_h;
    Camera c{};
    c.pos_x = desc.position.x;
    c.pos_y = desc.position.y;
    c.pos_z = desc.position.z;
    c.fwd_x = fwd.x;
    c.fwd_y = fwd.y;
    c.fwd_z = fwd.z;
    c.right_x = right.x;
    c.right_y = right.y;
    c.right_z = right.z;
    c.up_x = up.x;
    c.up_y = up.y;
    c.up_z = up.z;
    c.filter_stddev = desc.filter_stddev;
    c.ppo_x = desc.ppo_x;
    c.ppo_y = desc.ppo_y;
    c.lens_radius = desc.lens_radius;
    c.focus_distance = desc.focus_distance;
    c.film_width = static_cast<uint32_t>(width);
    c.film_height = static_cast<uint32_t>(height);
    c.width = c.film_width;
    c.height = c.film_height;
    if (desc.crop_width > 0) {
        bool fits = desc.crop_x >= 0 && desc.crop_y >= 0 && desc.crop_height > 0 &&
                    desc.crop_width <= width - desc.crop_x &&
                    desc.crop_height <= height - desc.crop_y;
        if (!fits)
            throw Error("the crop window " + std::to_string(desc.crop_width) + "x" +
                        std::to_string(desc.crop_height) + " at (" + std::to_string(desc.crop_x) +
                        ", " + std::to_string(desc.crop_y) + ") does not fit the " +
                        std::to_string(width) + "x" + std::to_string(height) + " film");
        c.crop_x = static_cast<uint32_t>(desc.crop_x);
        c.crop_y = static_cast<uint32_t>(desc.crop_y);
        c.width = static_cast<uint32_t>(desc.crop_width);
        c.height = static_cast<uint32_t>(desc.crop_height);
    }
    if (!(desc.near_clip >= 0.0f && desc.far_clip > desc.near_clip))
        throw Error("clip distances must satisfy 0 <= near_clip < far_clip");
    c.near_clip = desc.near_clip;
    c.far_clip = desc.far_clip;
    return c;
}

Scene load_scene(const std::string& spec, const std::map<std::string, std::string>& defines) {
    Scene s;
    if (make_builtin(spec, s)) return s;
    std::string names;
    for (const std::string& n : builtin_scene_names()) names += (names.empty() ? "" : ", ") + n;
    std::error_code ec;
    if (!std::filesystem::exists(spec, ec))
        throw Error("scene '" + spec + "': no such file and no built-in scene of that name (" +
                    "built-in: " + names + ")");
    if (std::filesystem::is_directory(spec, ec))
        throw Error(spec + ": cannot read scene file: it is a directory");
    std::ifstream f(spec);
    if (!f || f.peek() == std::ifstream::traits_type::eof())
        throw Error(spec + ": cannot read scene file" +
                    (errno ? std::string(": ") + std::strerror(errno) : std::string(" (empty)")));
    std::string ext = std::filesystem::path(spec).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".obj" || ext == ".ply") {
        s = ext == ".obj" ? load_obj(spec) : mesh_scene(spec, load_ply(spec));
        s.bare_mesh = true;
        return s;
    }
    if (ext == ".xml") return load_mitsuba(spec, defines);
    throw Error(spec + ": unsupported scene file format '" + ext + "' (this build reads .obj, " +
                ".ply and Mitsuba .xml files and the built-in scenes: " + names + ")");
}
}  // namespace tide
