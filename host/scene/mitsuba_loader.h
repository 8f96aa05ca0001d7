// Mitsuba 3 scene XML, the subset Tide renders. Anything else is an error naming file, line and
// element: unsupported elements, and every property an element does not read (a warning
// instead, for the few whose omission cannot change the image: mitsuba_ignored.cpp).
//   Structure: <scene version> (below 2: camelCase names upgraded to snake_case, as Mitsuba 3
//   does), <default name value> and $name (-D name=value wins), <include filename> (relative
//   to the including file, else to the scene file; its <scene>'s children are inserted; cycles
//   are errors), <path value> (a directory Mitsuba's file resolver searches first: meshes,
//   textures, maps and includes are found as Mitsuba finds them), ids and <ref> for bsdfs and
//   textures.
//   Values: float, integer, boolean, string, point and vector (x/y/z or value="x, y, z"), rgb,
//   spectrum (a constant, or wavelength:value pairs integrated against the CIE 1931 curves as
//   Mitsuba's RGB variants do: spectrum.h); NaN and infinity are errors everywhere.
//   <transform>: translate, scale, rotate, matrix, lookat, composed in document order.
//   <integrator type="path"> max_depth, rr_depth, hide_emitters; Mitsuba's defaults (max_depth
//   -1: unlimited) with or without an <integrator>; <integrator type="direct"> hide_emitters,
//   emitter_samples, bsdf_samples, shading_samples (at least 1 each: direct illumination with
//   MIS, rendered as the path integrator at depth 2, whose expectation it is); any other
//   integrator is an error naming it.
//   <sensor type="perspective"> fov and fov_axis (x, y, diagonal, smaller, larger) or
//   focal_length (default 50mm on a 36 x 24 mm film, as Mitsuba), principal_point_offset_x/y,
//   to_world, near_clip, far_clip;
//   <sensor type="orthographic"> to_world (its x scale: the image plane's half width), near_clip,
//   far_clip; <sensor type="thinlens"> as perspective (without principal_point_offset) with
//   aperture_radius (required) and focus_distance (default far_clip), to_world without scale;
//   each with a nested
//   <film type="hdrfilm"> width, height, crop_offset_x/y, crop_width/height (the image is the
//   window, rays those of the full film), <rfilter> box or gaussian (stddev; sampled by filter
//   importance, truncated at 4 sigma and at the window; a film without one is Gaussian, 0.5,
//   as in Mitsuba); <sampler> sample_count, seed (other sampler types warn:
//   Tide draws independent samples).
//   <shape> obj (filename, flip_tex_coords), ply (filename), serialized (filename,
//   shape_index; Mitsuba's compressed format: serialized_loader.h) -- a mesh file without
//   normals gets Mitsuba's angle-weighted vertex normals unless face_normals --, rectangle, disk (a
//   64-triangle fan), cube (rectangle, disk and cube with Mitsuba's uv), sphere (center, radius;
//   to_world may translate, rotate, scale uniformly) with to_world (vertex normals through its
//   inverse transpose), flip_normals, face_normals, one nested or referenced bsdf (else Mitsuba's
//   diffuse 0.5, black on an emitter) and a nested <emitter type="area"> radiance.
//   <bsdf> diffuse (reflectance), conductor (specular_reflectance times the exact Fresnel term
//   of the named material, or of eta and k; default "none", a perfect mirror), roughconductor
//   (distribution beckmann or ggx, alpha or alpha_u/alpha_v, material or eta and k; default
//   "none"), dielectric and thindielectric (int_ior, ext_ior: numbers or Mitsuba's named
//   indices), plastic (diffuse_reflectance, int_ior, ext_ior, nonlinear), roughplastic
//   (+ alpha, distribution beckmann or ggx; isotropic), twosided (Tide's opaque models are
//   two-sided already), and Tide's own phong (diffuse_reflectance, specular_reflectance, exponent)
//   and blinnphong (material, exponent). Reflectances must lie in [0, 1] (phong's two together
//   too). <texture> bitmap (filename, raw, filter_type bilinear or nearest, wrap_mode repeat or
//   clamp, to_uv) and checkerboard (color0, color1, to_uv), nested in a bsdf or by id and <ref>,
//   for diffuse reflectance, diffuse_reflectance (plastic, roughplastic, phong) and
//   specular_reflectance (phong, conductor) only.
//   Scene-level <emitter> point (position or to_world, intensity), spot (to_world: rotation,
//   translation, uniform scale; intensity, cutoff_angle, beam_width; no texture), directional
//   (direction or to_world, irradiance), constant (radiance), envmap (filename, scale,
//   to_world: a rotation); one environment at most.
#pragma once
#include <map>
#include <string>

#include "scene/scene.h"

namespace tide {
Scene load_mitsuba(const std::string& path, const std::map<std::string, std::string>& defines);
}  // namespace tide
