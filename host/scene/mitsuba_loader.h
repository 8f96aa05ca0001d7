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
//   spectrum (a constant, wavelength:value pairs or a file of them, integrated against the CIE
//   1931 curves as Mitsuba's RGB variants do: spectrum.h); NaN and infinity are errors
//   everywhere. <transform>: translate, scale, rotate, matrix, lookat, in document order.
//   Plugins: the integrators, sensors, films, filters, samplers, shapes, BSDFs, textures and
//   emitters, each with the parameters it reads, are the table of mitsuba_plugins.cpp (`tide
//   plugins`; the README prints it), which XmlReader::prop enforces. Mitsuba's defaults apply
//   where a file says nothing (unlimited depth, a Gaussian filter, a 50 mm lens, a one-sided
//   diffuse 0.5 on a shape without a bsdf, black on an area light).
#pragma once
#include <map>
#include <string>

#include "scene/scene.h"

namespace tide {
Scene load_mitsuba(const std::string& path, const std::map<std::string, std::string>& defines);
}  // namespace tide
