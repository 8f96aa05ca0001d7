// Built-in scenes: reference scenes with known geometry or known answers.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tide {
// The Cornell box as measured at Cornell (www.graphics.cornell.edu/online/box/data.html), with
// the RGB reflectances of Bitterli's resource (white, red, green) and its light.
Scene make_cornell_box();

// White furnace: the camera inside a closed sphere whose inside emits `le` and reflects with
// Lambertian albedo `albedo`. Every pixel converges to le / (1 - albedo).
Scene make_furnace(float albedo, float le);

// Material gallery: one sphere per BRDF model, and the Blinn-Phong series of the lecture
// (Bikker, "BRDFs", docs/brdfs.md; exponents 1, 10, 50, 500, 50000 on gold) under one area
// light.
Scene make_gallery();

std::vector<std::string> builtin_scene_names();
// Fills `out` with the built-in scene `name`; false when there is none of that name.
bool make_builtin(const std::string& name, Scene& out);
}  // namespace tide
