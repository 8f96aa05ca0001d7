// The throughput bench's scenes: the built-in Cornell box (32 triangles) and the same box with
// a 4 x 4 grid of displaced, finely tessellated spheres in front of its blocks, generated in code
// at about 100k and 1M triangles, and the 100k grid with spheres of 8 BRDF types (mixed100k:
// the multi-material case the wavefront's per-type shade kernels are for).
#pragma once
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tide::bench {
// "cornell", "spheres100k", "mixed100k" or "spheres1m"; throws tide::Error naming them for
// anything else.
Scene make_throughput_scene(const std::string& name);
// The names above, in order of size, and as one comma-separated string.
std::vector<std::string> throughput_scene_names();
std::string scene_list();
}  // namespace tide::bench
