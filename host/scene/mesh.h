// Helpers shared by the mesh readers (OBJ, PLY) and the Mitsuba shapes that place meshes.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tide {
// The bytes of mesh file `path`; throws tide::Error "PATH: cannot read FORMAT: why" when it is
// missing, not a regular file (a device or a pipe could be endless) or unreadable.
std::string read_mesh_file(const std::string& path, const std::string& format);

// Mitsuba's vertex normals for a mesh that has none (its obj, ply and serialized shapes without
// face_normals): at each vertex, the unit normals of its faces weighted by each face's angle
// there (Thuermer and Wuethrich 1998), normalized; the corners of a vertex are those with its
// id (ids: 3 per triangle, MeshData::vertex_ids). Faces of zero area add nothing; a vertex with
// no direction gets Mitsuba's (1, 0, 0). A triangle whose three normals are its face normal
// (within 1e-6) gets none: the geometric normal is the same shading.
void angle_weighted_normals(const std::vector<Triangle>& tris, const std::vector<uint32_t>& ids,
                            std::vector<TriangleShading>& shading);

// Makes a triangle's vertex normals unit length, or all zero (shade with the geometric normal)
// when one of them has no direction: interpolating towards a zero or non-finite normal would
// give the kernels a shading normal that normalizes to NaN somewhere on the triangle.
inline void clean_normals(TriangleShading& sh) {
    for (const glm::vec3& n : sh.n) {
        bool finite = std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z);
        if (!finite || (n.x == 0.0f && n.y == 0.0f && n.z == 0.0f)) {
            for (glm::vec3& m : sh.n) m = glm::vec3(0.0f);
            return;
        }
    }
    // Divided by the largest component first, so that huge normals do not overflow the length.
    for (glm::vec3& n : sh.n) {
        n /= glm::max(std::fabs(n.x), glm::max(std::fabs(n.y), std::fabs(n.z)));
        n = glm::normalize(n);
    }
}
}  // namespace tide
