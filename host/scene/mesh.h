// Helpers shared by the mesh readers (OBJ, PLY) and the Mitsuba shapes that place meshes.
#pragma once
#include <cmath>

#include "scene/scene.h"

namespace tide {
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
