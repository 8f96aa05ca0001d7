#include "scene/mesh.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "error.h"

namespace tide {
std::string read_mesh_file(const std::string& path, const std::string& format) {
    const std::string why = path + ": cannot read " + format + ": ";
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error(why + "no such file");
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(why + "not a regular file");
    std::ifstream f(path, std::ios::binary);
    std::string bytes;
    if (f) {
        f.seekg(0, std::ios::end);
        bytes.resize(static_cast<size_t>(f.tellg()));
        f.seekg(0);
        f.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    if (!f) throw Error(why + std::strerror(errno));
    return bytes;
}

void angle_weighted_normals(const std::vector<Triangle>& tris, const std::vector<uint32_t>& ids,
                            std::vector<TriangleShading>& shading) {
    std::unordered_map<uint32_t, glm::dvec3> sums;
    std::vector<glm::dvec3> faces(tris.size(), glm::dvec3(0.0));  // unit face normals
    for (size_t i = 0; i < tris.size(); ++i) {
        const float* v = &tris[i].v0x;
        glm::dvec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = glm::dvec3(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
        glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        double len = glm::length(n);
        if (len > 0.0) faces[i] = n / len;
        for (int k = 0; k < 3; ++k) {
            glm::dvec3& s = sums[ids[3 * i + k]];
            if (!(len > 0.0)) continue;
            glm::dvec3 d0 = glm::normalize(p[(k + 1) % 3] - p[k]),
                       d1 = glm::normalize(p[(k + 2) % 3] - p[k]);
            s += faces[i] * std::acos(glm::clamp(glm::dot(d0, d1), -1.0, 1.0));
        }
    }
    for (size_t i = 0; i < tris.size(); ++i) {
        bool flat = true;
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 s = sums[ids[3 * i + k]];
            double len = glm::length(s);
            glm::dvec3 n = len > 0.0 ? s / len : glm::dvec3(1.0, 0.0, 0.0);
            shading[i].n[k] = glm::vec3(n);
            flat = flat && glm::length(n - faces[i]) < 1e-6;
        }
        // Normals all the face's own (a vertex of this face alone): the geometric normal, the
        // same shading without the interpolation (and without TIDE_SHADING_NORMALS).
        if (flat)
            for (glm::vec3& n : shading[i].n) n = glm::vec3(0.0f);
    }
}
}  // namespace tide
