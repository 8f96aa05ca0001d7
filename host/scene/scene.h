// Scene description on the host: triangles with a material each, and a camera. Built-in scenes
// come from builtin.cpp; load_scene() resolves a command-line SCENE argument.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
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
    glm::vec3 specular{0.0f};  // ks / F0 / tint
    glm::vec3 eta{1.0f}, k{0.0f};
    float exponent = 1.0f;
    float alpha_x = 0.1f, alpha_y = 0.1f;
    float ior = 1.5f;
};

struct CameraDesc {
    glm::vec3 position{0.0f}, target{0.0f, 0.0f, 1.0f}, up{0.0f, 1.0f, 0.0f};
    float vfov_deg = 40.0f;      // vertical field of view
    float filter_stddev = 0.0f;  // 0: box pixel filter; > 0: Gaussian sigma in pixels
};

struct Scene {
    std::string name;
    std::vector<Triangle> triangles;
    std::vector<uint32_t> material_of;  // per triangle, index into materials
    std::vector<SceneMaterial> materials;
    CameraDesc camera;
    int width = 512, height = 512;  // default resolution
    // Render settings a scene file may carry (0 or -1: not given); command-line options win.
    uint32_t spp = 0, max_depth = 0, rr_depth = 0;
    int64_t seed = -1;

    uint32_t add_material(const SceneMaterial& m);
    void add_triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, uint32_t mat);
    // Quad a-b-c-d (in order around its edge) as two triangles with the winding of a-b-c.
    void add_quad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
                  uint32_t mat);
};

// Pinhole camera for a width x height film, in the device layout.
Camera make_camera(const CameraDesc& desc, int width, int height);

// SCENE argument: a built-in name (see builtin_scene_names()) or a file (.obj, or Mitsuba .xml
// with `defines` for its $name parameters). Throws tide::Error.
Scene load_scene(const std::string& spec, const std::map<std::string, std::string>& defines = {});
}  // namespace tide
