// A bare mesh as a preview. An OBJ or PLY file given as the whole scene (Scene::bare_mesh) has
// no camera and, unless its MTL materials emit, no light: it would render black. Its camera is
// camera_for_mesh's (framed from its bounds), and when it has no emitter of its own it is lit
// by a uniform white environment: a constant environment of radiance 1, as Mitsuba's
// `constant` emitter (scene/mitsuba_emitters.cpp), so that a Lambert surface shows its
// albedo times its unoccluded fraction. A mesh that brings its own light is not bare and keeps
// its image. tide render prints both, stores the light as tide:preview_light in the EXR, and
// turns it off with --no-preview-light.
#pragma once
#include <cstddef>
#include <string>

#include "scene/scene.h"

namespace tide {
// Radiance of the preview light, every channel.
constexpr float kPreviewRadiance = 1.0f;

// The lights prepare_scene will make (scene/device_scene.cpp): emissive spheres and emissive
// triangles of positive area, point lights of positive intensity, an environment map, a
// constant environment of positive radiance. None: the image is black.
size_t count_emitters(const Scene& scene);

// For a bare mesh without an emitter: adds the preview light and returns true. Any other
// scene is left as it is (false).
bool add_preview_light(Scene& scene);

// "bounds (x, y, z) to (x, y, z); camera at (x, y, z) looking at (x, y, z), vertical fov F
// degrees": how a bare mesh is framed, for printing.
std::string describe_mesh_framing(const Scene& scene);
}  // namespace tide
