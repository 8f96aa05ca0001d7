#include "throughput/scenes.h"

#include <cmath>

#include "error.h"
#include "scene/builtin.h"
#include "scene/materials.h"

namespace tide::bench {
namespace {
using glm::vec3;

// A sphere of radius r around c, displaced along its normal by a few smooth bumps, tessellated
// as an n x 2n grid in (theta, phi): 4 n^2 triangles (those at the poles are degenerate).
void add_displaced_sphere(Scene& s, vec3 c, float r, int n, uint32_t mat, float phase) {
    const int rows = n, cols = 2 * n;
    auto vertex = [&](int i, int j) {
        float theta = TIDE_PI * static_cast<float>(i) / rows;
        float phi = 2.0f * TIDE_PI * static_cast<float>(j % cols) / cols;
        vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
        float bump = 0.12f * std::sin(6.0f * theta + phase) * std::cos(5.0f * phi) +
                     0.04f * std::sin(23.0f * theta) * std::sin(19.0f * phi + phase);
        return c + r * (1.0f + bump) * d;
    };
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j)
            s.add_quad(vertex(i, j), vertex(i, j + 1), vertex(i + 1, j + 1), vertex(i + 1, j), mat);
}

// The Cornell box with 16 spheres of 4 n^2 triangles each, in a plane in front of the blocks:
// all of the box's white Lambert material, or with `mixed` of 8 BRDF types in turn (GGX for
// the rough ones: Beckmann keeps a shade kernel scalar).
Scene sphere_grid(const std::string& name, int n, bool mixed = false) {
    Scene s = make_cornell_box();
    s.name = name;
    std::vector<uint32_t> mats = {0};  // the box's white Lambert material
    if (mixed) {
        mats = {s.add_material(lambert("red lambert", vec3(0.7f, 0.2f, 0.2f))),
                s.add_material(mirror("mirror")),
                s.add_material(dielectric("glass", 1.5f)),
                s.add_material(phong("phong", vec3(0.2f, 0.3f, 0.6f), vec3(0.4f), 100.0f)),
                s.add_material(blinn_phong("blinn-phong gold", metal("gold"), 50.0f)),
                s.add_material(rough_conductor("ggx copper", metal("copper"), 0.15f, 0.15f)),
                s.add_material(plastic("plastic", vec3(0.1f, 0.5f, 0.2f), 1.5f)),
                s.add_material(rough_plastic("rough plastic", vec3(0.6f, 0.5f, 0.1f), 1.5f, 0.2f))};
    }
    for (int gy = 0; gy < 4; ++gy)
        for (int gx = 0; gx < 4; ++gx) {
            vec3 c(98.0f + 120.0f * gx, 90.0f + 120.0f * gy, 140.0f);
            uint32_t m = mats[(4 * gy + gx) % mats.size()];
            add_displaced_sphere(s, c, 44.0f, n, m, 0.7f * (4 * gy + gx));
        }
    return s;
}
}  // namespace

std::string scene_list() {
    std::string s;
    for (const std::string& n : throughput_scene_names()) s += (s.empty() ? "" : ", ") + n;
    return s;
}

std::vector<std::string> throughput_scene_names() {
    return {"cornell", "spheres100k", "mixed100k", "spheres1m"};
}

Scene make_throughput_scene(const std::string& name) {
    if (name == "cornell") return make_cornell_box();
    if (name == "spheres100k") return sphere_grid(name, 40);  // 16 x 4 x 40^2 = 102,400
    if (name == "mixed100k") return sphere_grid(name, 40, true);
    if (name == "spheres1m") return sphere_grid(name, 125);  // 16 x 4 x 125^2 = 1,000,000
    throw Error("unknown bench scene '" + name + "' (" + scene_list() + ")");
}
}  // namespace tide::bench
