// Mitsuba 3 scene XML, the subset Tide renders so far (the rest is an error naming file, line
// and element):
//   <scene version>, <default name value>, $name substitution (-D name=value on the command
//   line wins over <default>), id/ref for bsdfs;
//   <integrator type="path"> max_depth, rr_depth; <sensor type="perspective"> fov, fov_axis
//   (x or y), to_world; nested <film type="hdrfilm"> width, height, <rfilter> box or gaussian
//   (stddev; sampled by filter importance, truncated at 4 sigma) and <sampler>
//   sample_count, seed;
//   <scene version> below 2 upgraded (camelCase names to snake_case, as Mitsuba 3 does);
//   <shape> obj (filename, flip_tex_coords), ply (filename), rectangle, disk (a 64-triangle
//   fan), cube (rectangle, disk and cube with Mitsuba's uv) with to_world (vertex normals
//   through its inverse transpose), flip_normals, face_normals, a nested or referenced bsdf and
//   a nested <emitter type="area"> radiance; <bsdf> diffuse
//   (reflectance), conductor (a mirror tinted by specular_reflectance or by the named material's
//   normal-incidence reflectance), roughconductor (distribution beckmann or ggx, alpha or
//   alpha_u/alpha_v, material), dielectric (int_ior, ext_ior), plastic (diffuse_reflectance,
//   int_ior), roughplastic
//   (+ alpha), twosided (Tide's opaque models are two-sided already), and Tide's own phong
//   (diffuse_reflectance, specular_reflectance, exponent) and blinnphong (material, exponent);
//   values float, integer, boolean, string, point, vector, rgb, spectrum (a constant);
//   <transform> translate, scale, rotate, matrix, lookat, composed in document order.
#pragma once
#include <map>
#include <string>

#include "scene/scene.h"

namespace tide {
Scene load_mitsuba(const std::string& path, const std::map<std::string, std::string>& defines);
}  // namespace tide
