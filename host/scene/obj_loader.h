// Wavefront OBJ/MTL scenes through tinyobjloader. Material mapping (the MTL illum modes):
//   illum 0, 1       Lambert with Kd (a Ks is ignored, with a warning)
//   illum 2 (and any mode not listed)   Lambert with Kd; with Ks > 0, modified Phong with kd = Kd,
//                    ks = Ks, exponent Ns (kd + ks must not exceed 1 per channel)
//   illum 3          mirror tinted Ks when Kd is black, else as illum 2
//   illum 4, 6, 7, 9 smooth dielectric with index Ni
//   Ke > 0           the material also emits Ke (an area light on the front side)
// Faces without a material are Lambert grey 0.5. OBJ has no camera: one is placed in front of
// the bounding box (+z side, y up), looking at its centre.
#pragma once
#include <string>

#include "scene/scene.h"

namespace tide {
// Throws tide::Error naming the file (and the line, where it can be found) on bad input.
Scene load_obj(const std::string& path);

// The triangles of an OBJ file only (materials ignored), for scene formats that assign their
// own (Mitsuba's obj shape).
std::vector<Triangle> load_obj_triangles(const std::string& path);
}  // namespace tide
