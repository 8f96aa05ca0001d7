// Wavefront OBJ/MTL scenes through tinyobjloader. Material mapping (the MTL illum modes):
//   illum 0, 1       Lambert with Kd (a Ks is ignored, with a warning)
//   illum 2 (and any mode not listed)   Lambert with Kd; with Ks > 0, modified Phong with kd = Kd,
//                    ks = Ks, exponent Ns (kd + ks must not exceed 1 per channel)
//   illum 3          mirror tinted Ks when Kd is black, else as illum 2
//   illum 4, 6, 7, 9 smooth dielectric with index Ni
//   Ke > 0           the material also emits Ke (an area light on the front side)
// Faces without a material are Lambert grey 0.5. OBJ has no camera: one is placed in front of
// the bounding box (+z side, y up), looking at its centre (camera_for_mesh).
// Shading: a face's vertex normals (vn) where all its corners have one, else the geometric
// normal; its texture coordinates (vt) where all its corners have one, else barycentric, with
// v flipped to 1 - v (Mitsuba's flip_tex_coords default: OBJ's v points up, Tide's textures have
// v = 0 at the top row). Non-finite v, vn or vt values are errors.
#pragma once
#include <string>

#include "scene/scene.h"

namespace tide {
// Throws tide::Error naming the file (and the line, where it can be found) on bad input.
Scene load_obj(const std::string& path);

// The triangles of an OBJ file with their normals and texture coordinates (materials ignored),
// for scene formats that assign their own (Mitsuba's obj shape); `flip_tex_coords` maps v to
// 1 - v.
MeshData load_obj_mesh(const std::string& path, bool flip_tex_coords);
}  // namespace tide
