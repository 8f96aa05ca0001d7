// Scene description on the host: triangles with a material each, and a camera. Built-in scenes
// come from builtin.cpp; load_scene() resolves a command-line SCENE argument.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "kernels/shared/geometry.h"
#include "kernels/shared/scene_types.h"

namespace tide {
struct SceneMaterial {
    std::string name;
    uint32_t type = TIDE_BRDF_LAMBERT;
    glm::vec3 albedo{0.0f};
    glm::vec3 emission{0.0f};  // radiance, emitted along the winding normal only
};

struct CameraDesc {
    glm::vec3 position{0.0f}, target{0.0f, 0.0f, 1.0f}, up{0.0f, 1.0f, 0.0f};
    float vfov_deg = 40.0f;  // vertical field of view
};

struct Scene {
    std::string name;
    std::vector<Triangle> triangles;
    std::vector<uint32_t> material_of;  // per triangle, index into materials
    std::vector<SceneMaterial> materials;
    CameraDesc camera;
    int width = 512, height = 512;  // default resolution

    uint32_t add_material(const SceneMaterial& m);
    void add_triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, uint32_t mat);
    // Quad a-b-c-d (in order around its edge) as two triangles with the winding of a-b-c.
    void add_quad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
                  uint32_t mat);
};

// Pinhole camera for a width x height film, in the device layout.
Camera make_camera(const CameraDesc& desc, int width, int height);

// SCENE argument: a built-in name (see builtin_scene_names()) or a file. Throws tide::Error.
Scene load_scene(const std::string& spec);
}  // namespace tide
