// Mitsuba scene objects that stand on their own, read into Tide's scene description: the
// sensor (with its film, filter and sampler), scene-level emitters and textures. Each reads
// its element completely and reports what it does not support (XmlReader::check_read).
#pragma once
#include <pugixml.hpp>

#include "scene/mitsuba_xml.h"
#include "scene/scene.h"

namespace tide {
// <sensor type="perspective"> with <film type="hdrfilm">, <rfilter> and <sampler>: camera,
// resolution, crop window, clip distances, sample count and seed.
void read_sensor(const XmlReader& xml, pugi::xml_node n, Scene& scene);

// A scene-level <emitter>: point and spot (Scene::point_lights), directional, projector (its
// image goes to Scene::textures), constant or envmap (Scene::environment; one at most; an
// envmap's image goes to Scene::textures).
void read_emitter(const XmlReader& xml, pugi::xml_node n, Scene& scene);

// Mitsuba's perspective field of view of element n (a perspective sensor, a projector),
// returned as the vertical angle for width / height `aspect`: `fov` along `fov_axis` (x, y,
// diagonal, smaller or larger), or else `focal_length` (a length in mm, default 50 mm, the
// default of both) on a 36 x 24 mm film, which gives the angle along the diagonal.
float vfov_degrees(const XmlReader& xml, pugi::xml_node n, float aspect);

// <texture type="bitmap"> or <texture type="checkerboard">: a reflectance, or a normal or bump
// map's texture, whose values are unbounded.
SceneTexture read_texture(const XmlReader& xml, pugi::xml_node n);
// A reflectance's texture must lie in [0, 1]: else an error at node `at` (where it is used).
void check_reflectance(const XmlReader& xml, pugi::xml_node at, const SceneTexture& t);
// An emitted radiance's texture must not be negative: else an error at node `at`.
void check_radiance(const XmlReader& xml, pugi::xml_node at, const SceneTexture& t);
// The largest value of each channel a texture takes.
glm::vec3 texture_max(const SceneTexture& t);
// A texture as a float parameter (a mask's opacity, a roughness), one value in every channel:
// Mitsuba reads a bitmap's luminance and a checkerboard colour's channel mean, its colours
// exchanged (docs/brdfs.md, "Null and mask").
SceneTexture scalar_texture(const SceneTexture& t);
// Refuses a mesh_attribute where Tide reads textures by (u, v) only (`what`: the use).
void colour_only(const XmlReader& xml, pugi::xml_node at, const SceneTexture& t,
                 const std::string& what);

// For m = s R with R a rotation: s (> 0); for m = s R times a mirror: -s; for any other m
// (non-uniform scale, shear, singular): 0. Relative tolerance 1e-5.
float similarity_scale(const glm::mat3& m);
bool is_identity(const glm::mat3& m);  // within 1e-5 per entry
}  // namespace tide
