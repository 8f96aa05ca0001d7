#include "scene/preview.h"

#include <cstdio>

#include "scene/device_scene.h"

namespace tide {
namespace {
bool positive(const glm::vec3& c) {
    return glm::max(c.r, glm::max(c.g, c.b)) > 0.0f;
}

std::string point(const glm::vec3& p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", p.x, p.y, p.z);
    return buf;
}
}  // namespace

size_t count_emitters(const Scene& scene) {
    size_t n = 0;
    const size_t ntri = scene.triangles.size();
    for (size_t i = 0; i < ntri + scene.spheres.size(); ++i) {
        uint32_t mi = i < ntri ? scene.material_of[i] : scene.spheres[i - ntri].material;
        if (mi >= scene.materials.size() || !positive(scene.materials[mi].emission)) continue;
        n += i >= ntri || triangle_can_emit(scene.triangles[i]);  // as prepare_scene
    }
    for (const PointLight& l : scene.point_lights) n += positive(l.intensity);
    for (const DirectionalLight& l : scene.directional_lights) n += positive(l.irradiance);
    for (const ProjectorLight& l : scene.projectors) n += positive(l.irradiance * l.scale);
    const SceneEnvironment& env = scene.environment;
    n += env.present && (env.texture >= 0 || positive(env.radiance));
    return n;
}

bool add_preview_light(Scene& scene) {
    if (!scene.bare_mesh || count_emitters(scene) > 0) return false;
    // A bare mesh has no environment (OBJ and PLY have none), so this is the only one.
    scene.environment = SceneEnvironment{};
    scene.environment.present = true;
    scene.environment.radiance = glm::vec3(kPreviewRadiance);
    return true;
}

std::string describe_mesh_framing(const Scene& scene) {
    const Bounds b = mesh_bounds(scene.triangles);
    char fov[64];
    std::snprintf(fov, sizeof fov, ", vertical fov %g degrees", scene.camera.vfov_deg);
    return "bounds " + point(b.lo) + " to " + point(b.hi) + "; camera at " +
           point(scene.camera.position) + " looking at " + point(scene.camera.target) + fov;
}
}  // namespace tide
