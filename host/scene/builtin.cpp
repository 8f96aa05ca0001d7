#include "scene/builtin.h"

#include "scene/materials.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <glm/gtc/constants.hpp>

namespace tide {
namespace {
using glm::vec3;

// Adds quad q with its winding turned so that its normal points towards (inward) or away from
// (outward) `ref`.
void add_oriented_quad(Scene& s, std::array<vec3, 4> q, vec3 ref, bool towards, uint32_t mat) {
    vec3 n = glm::cross(q[1] - q[0], q[2] - q[0]);
    vec3 c = 0.25f * (q[0] + q[1] + q[2] + q[3]);
    bool faces_ref = glm::dot(n, ref - c) > 0.0f;
    if (faces_ref != towards) std::swap(q[1], q[3]);
    s.add_quad(q[0], q[1], q[2], q[3], mat);
}

void add_block(Scene& s, const std::array<std::array<vec3, 4>, 5>& faces, uint32_t mat) {
    vec3 center(0.0f);
    for (const auto& f : faces)
        for (const vec3& v : f) center += v / 20.0f;
    center.y = faces[0][0].y * 0.5f;  // faces[0] is the top
    for (const auto& f : faces) add_oriented_quad(s, f, center, false, mat);
}
}  // namespace

Scene make_cornell_box() {
    Scene s;
    s.name = "cornell";
    uint32_t white = s.add_material(lambert("white", {0.725f, 0.71f, 0.68f}));
    uint32_t red = s.add_material(lambert("red", {0.63f, 0.065f, 0.05f}));
    uint32_t green = s.add_material(lambert("green", {0.14f, 0.45f, 0.091f}));
    uint32_t light = s.add_material(lambert("light", {0.78f, 0.78f, 0.78f}, {17.0f, 12.0f, 4.0f}));
    const vec3 room(278.0f, 274.4f, 279.6f);
    auto wall = [&](std::array<vec3, 4> q, uint32_t m) { add_oriented_quad(s, q, room, true, m); };
    wall({vec3(552.8f, 0, 0), vec3(0, 0, 0), vec3(0, 0, 559.2f), vec3(549.6f, 0, 559.2f)}, white);
    wall({vec3(556, 548.8f, 0), vec3(556, 548.8f, 559.2f), vec3(0, 548.8f, 559.2f),
          vec3(0, 548.8f, 0)},
         white);
    wall({vec3(549.6f, 0, 559.2f), vec3(0, 0, 559.2f), vec3(0, 548.8f, 559.2f),
          vec3(556, 548.8f, 559.2f)},
         white);
    wall({vec3(0, 0, 559.2f), vec3(0, 0, 0), vec3(0, 548.8f, 0), vec3(0, 548.8f, 559.2f)}, green);
    wall({vec3(552.8f, 0, 0), vec3(549.6f, 0, 559.2f), vec3(556, 548.8f, 559.2f),
          vec3(556, 548.8f, 0)},
         red);
    // The light, just below the ceiling, facing down.
    add_oriented_quad(s,
                      {vec3(343, 548.7f, 227), vec3(343, 548.7f, 332), vec3(213, 548.7f, 332),
                       vec3(213, 548.7f, 227)},
                      vec3(278, 0, 279.5f), true, light);
    add_block(s,
              {{{vec3(130, 165, 65), vec3(82, 165, 225), vec3(240, 165, 272), vec3(290, 165, 114)},
                {vec3(290, 0, 114), vec3(290, 165, 114), vec3(240, 165, 272), vec3(240, 0, 272)},
                {vec3(130, 0, 65), vec3(130, 165, 65), vec3(290, 165, 114), vec3(290, 0, 114)},
                {vec3(82, 0, 225), vec3(82, 165, 225), vec3(130, 165, 65), vec3(130, 0, 65)},
                {vec3(240, 0, 272), vec3(240, 165, 272), vec3(82, 165, 225), vec3(82, 0, 225)}}},
              white);
    add_block(
        s,
        {{{vec3(423, 330, 247), vec3(265, 330, 296), vec3(314, 330, 456), vec3(472, 330, 406)},
          {vec3(423, 0, 247), vec3(423, 330, 247), vec3(472, 330, 406), vec3(472, 0, 406)},
          {vec3(472, 0, 406), vec3(472, 330, 406), vec3(314, 330, 456), vec3(314, 0, 456)},
          {vec3(314, 0, 456), vec3(314, 330, 456), vec3(265, 330, 296), vec3(265, 0, 296)},
          {vec3(265, 0, 296), vec3(265, 330, 296), vec3(423, 330, 247), vec3(423, 0, 247)}}},
        white);
    // Focal length 0.035 and a 0.025 x 0.025 film: vfov = 2 atan(0.0125 / 0.035).
    s.camera.position = vec3(278, 273, -800);
    s.camera.target = vec3(278, 273, -799);
    s.camera.up = vec3(0, 1, 0);
    s.camera.vfov_deg = 2.0f * std::atan(0.0125f / 0.035f) * 180.0f / glm::pi<float>();
    // Mitsuba's defaults, which scenes/cornell-box.xml gets, so both render alike: the clip
    // distances, the Gaussian pixel filter and unlimited depth.
    s.camera.near_clip = 1e-2f;
    s.camera.far_clip = 1e4f;
    s.camera.filter_stddev = kMitsubaFilterStddev;
    s.max_depth = UINT32_MAX;
    return s;
}

Scene make_furnace(float albedo, float le) {
    Scene s;
    s.name = "furnace";
    uint32_t m = s.add_material(lambert("furnace", vec3(albedo), vec3(le)));
    s.spheres.push_back({vec3(0.0f), 1.0f, m, true});  // analytic, facing inwards
    s.camera.position = vec3(0.0f);
    s.camera.target = vec3(0, 0, 1);
    s.camera.vfov_deg = 60.0f;
    s.width = s.height = 64;
    return s;
}

Scene make_gallery() {
    Scene s;
    s.name = "gallery";
    uint32_t floor = s.add_material(lambert("floor", vec3(0.45f)));
    uint32_t wall = s.add_material(lambert("wall", vec3(0.6f)));
    uint32_t light = s.add_material(lambert("light", vec3(0.0f), vec3(5.0f)));
    s.add_quad(vec3(-12, 0, -8), vec3(-12, 0, 8), vec3(12, 0, 8), vec3(12, 0, -8), floor);
    s.add_quad(vec3(-12, 0, 4), vec3(-12, 10, 4), vec3(12, 10, 4), vec3(12, 0, 4), wall);
    // One area light above the spheres, facing down.
    s.add_quad(vec3(-4, 7, -3), vec3(4, 7, -3), vec3(4, 7, 2), vec3(-4, 7, 2), light);
    // Back row: the Blinn-Phong series of the lecture (Bikker, "BRDFs", docs/brdfs.md) on
    // gold, exponents 1 .. 50000.
    const float exps[] = {1, 10, 50, 500, 50000};
    for (int i = 0; i < 5; ++i) {
        uint32_t m = s.add_material(
            blinn_phong("blinn-phong " + std::to_string(int(exps[i])), metal("gold"), exps[i]));
        s.spheres.push_back({vec3(4.4f - 2.2f * i, 1.0f, 1.5f), 1.0f, m});  // left to right
    }
    // Front row: one sphere per model.
    std::vector<SceneMaterial> front = {
        lambert("lambert", vec3(0.7f, 0.2f, 0.2f)),
        mirror("mirror"),
        dielectric("glass", 1.5f),
        phong("modified phong", vec3(0.2f, 0.3f, 0.6f), vec3(0.4f), 100.0f),
        rough_conductor("ggx copper", metal("copper"), 0.15f, 0.15f),
        rough_conductor("beckmann aniso aluminium", metal("aluminium"), 0.05f, 0.4f, true),
        plastic("plastic", vec3(0.1f, 0.5f, 0.2f), 1.5f),
        rough_plastic("rough plastic", vec3(0.6f, 0.5f, 0.1f), 1.5f, 0.2f)};
    for (size_t i = 0; i < front.size(); ++i)
        s.spheres.push_back(
            {vec3(5.25f - 1.5f * i, 0.65f, -1.2f), 0.65f, s.add_material(front[i])});
    s.camera.position = vec3(0, 4.2f, -11.5f);
    s.camera.target = vec3(0, 0.9f, 0);
    s.camera.vfov_deg = 32.0f;
    s.width = 768;
    s.height = 384;
    return s;
}

std::vector<std::string> builtin_scene_names() {
    return {"cornell", "furnace", "gallery"};
}

bool make_builtin(const std::string& name, Scene& out) {
    if (name == "cornell") {
        out = make_cornell_box();
        return true;
    }
    if (name == "gallery") {
        out = make_gallery();
        return true;
    }
    if (name == "furnace") {
        out = make_furnace(0.8f, 1.0f);
        return true;
    }
    return false;
}
}  // namespace tide
