#include "scene/obj_loader.h"

#include <tiny_obj_loader.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "error.h"
#include "scene/materials.h"

namespace tide {
namespace {
// Line number (1-based) of the n-th line of `path` starting with `prefix`, or 0.
int line_of_nth(const std::string& path, const std::string& prefix, size_t n) {
    std::ifstream f(path);
    size_t seen = 0;
    int line_no = 0;
    for (std::string line; std::getline(f, line);) {
        ++line_no;
        if (line.compare(0, prefix.size(), prefix) == 0 && seen++ == n) return line_no;
    }
    return 0;
}

std::string where(const std::string& path, int line) {
    return line > 0 ? path + ":" + std::to_string(line) : path;
}

bool finite3(const float* v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// The material's MTL file and line ("newmtl name"), for messages.
std::string mtl_where(const std::string& obj_path, const std::string& name) {
    std::ifstream f(obj_path);
    std::filesystem::path dir = std::filesystem::path(obj_path).parent_path();
    for (std::string line; std::getline(f, line);) {
        if (line.compare(0, 7, "mtllib ") != 0) continue;
        std::string mtl = (dir / line.substr(7)).string();
        while (!mtl.empty() && std::isspace(static_cast<unsigned char>(mtl.back()))) mtl.pop_back();
        std::ifstream m(mtl);
        int n = 0;
        for (std::string l; std::getline(m, l);) {
            ++n;
            if (l.rfind("newmtl", 0) == 0 && l.find(name) != std::string::npos)
                return mtl + ":" + std::to_string(n);
        }
    }
    return obj_path;
}

SceneMaterial convert(const tinyobj::material_t& m, const std::string& obj_path) {
    glm::vec3 kd(m.diffuse[0], m.diffuse[1], m.diffuse[2]);
    glm::vec3 ks(m.specular[0], m.specular[1], m.specular[2]);
    glm::vec3 ke(m.emission[0], m.emission[1], m.emission[2]);
    auto bad = [&](const std::string& what) {
        return Error(mtl_where(obj_path, m.name) + ": material '" + m.name + "': " + what);
    };
    for (const float* v : {m.diffuse, m.specular, m.emission})
        if (!finite3(v) || v[0] < 0 || v[1] < 0 || v[2] < 0)
            throw bad("negative or non-finite colour");
    if (glm::max(kd.r, glm::max(kd.g, kd.b)) > 1.0f)
        throw bad("Kd above 1 (it would create energy)");
    SceneMaterial out;
    float ks_max = glm::max(ks.r, glm::max(ks.g, ks.b));
    switch (m.illum) {
        case 0:
        case 1:
            if (ks_max > 0.0f)
                std::fprintf(stderr, "tide: warning: %s: material '%s': illum %d ignores Ks\n",
                             mtl_where(obj_path, m.name).c_str(), m.name.c_str(), m.illum);
            out = lambert(m.name, kd);
            break;
        case 4:
        case 6:
        case 7:
        case 9:
            if (!(m.ior > 0.0f) || !std::isfinite(m.ior)) throw bad("Ni must be positive");
            out = dielectric(m.name, m.ior);
            break;
        case 3:
            if (glm::max(kd.r, glm::max(kd.g, kd.b)) == 0.0f && ks_max > 0.0f) {
                out = mirror(m.name, ks);
                break;
            }
            [[fallthrough]];
        default:
            if (ks_max > 0.0f) {
                glm::vec3 sum = kd + ks;
                if (glm::max(sum.r, glm::max(sum.g, sum.b)) > 1.0f + 1e-6f)
                    throw bad("Kd + Ks above 1 (modified Phong would create energy)");
                if (!(m.shininess >= 0.0f) || !std::isfinite(m.shininess))
                    throw bad("Ns must be >= 0");
                out = phong(m.name, kd, ks, m.shininess);
            } else {
                out = lambert(m.name, kd);
            }
    }
    out.emission = ke;
    return out;
}
}  // namespace

namespace {
// Parses an OBJ file with tinyobjloader, triangulated, and checks what would silently change
// the image: rejected face indices and non-finite vertices.
void read_obj(const std::string& path, tinyobj::ObjReader& reader) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = std::filesystem::path(path).parent_path().string();
    if (!reader.ParseFromFile(path, config)) {
        std::string err = reader.Error();
        while (!err.empty() && err.back() == '\n') err.pop_back();
        throw Error(path + ": cannot read OBJ: " + (err.empty() ? "unknown error" : err));
    }
    if (!reader.Warning().empty()) {
        std::string w = reader.Warning();
        while (!w.empty() && w.back() == '\n') w.pop_back();
        // A face whose indices tinyobjloader rejected would silently vanish from the image.
        if (w.find("out of bounds") != std::string::npos) throw Error(path + ": " + w);
        std::fprintf(stderr, "tide: warning: %s: %s\n", path.c_str(), w.c_str());
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    for (size_t i = 0; i < attrib.vertices.size() / 3; ++i)
        if (!finite3(&attrib.vertices[3 * i]))
            throw Error(where(path, line_of_nth(path, "v ", i)) + ": vertex " +
                        std::to_string(i + 1) + " is not finite");
}

// Calls f(triangle, material id or -1) for every triangle, in file order.
template <typename F>
void for_each_triangle(const tinyobj::ObjReader& reader, F f) {
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const auto& idx = shape.mesh.indices;
        for (size_t k = 0; k + 2 < idx.size(); k += 3) {
            const float* v[3];
            for (int j = 0; j < 3; ++j) v[j] = &attrib.vertices[3 * idx[k + j].vertex_index];
            Triangle t = {v[0][0], v[0][1], v[0][2], v[1][0], v[1][1],
                          v[1][2], v[2][0], v[2][1], v[2][2]};
            f(t, shape.mesh.material_ids.empty() ? -1 : shape.mesh.material_ids[k / 3]);
        }
    }
}
}  // namespace

std::vector<Triangle> load_obj_triangles(const std::string& path) {
    tinyobj::ObjReader reader;
    read_obj(path, reader);
    std::vector<Triangle> tris;
    for_each_triangle(reader, [&](const Triangle& t, int) { tris.push_back(t); });
    if (tris.empty()) throw Error(path + ": no faces");
    return tris;
}

Scene load_obj(const std::string& path) {
    tinyobj::ObjReader reader;
    read_obj(path, reader);
    Scene s;
    s.name = std::filesystem::path(path).filename().string();
    const std::vector<tinyobj::material_t>& mats = reader.GetMaterials();
    for (const tinyobj::material_t& m : mats) s.add_material(convert(m, path));
    uint32_t fallback = UINT32_MAX;
    for_each_triangle(reader, [&](const Triangle& t, int mi) {
        if (mi < 0 || static_cast<size_t>(mi) >= mats.size()) {
            if (fallback == UINT32_MAX)
                fallback = s.add_material(lambert("default", glm::vec3(0.5f)));
            mi = static_cast<int>(fallback);
        }
        s.triangles.push_back(t);
        s.material_of.push_back(static_cast<uint32_t>(mi));
        s.shading.emplace_back();
    });
    if (s.triangles.empty()) throw Error(path + ": no faces");
    s.camera = camera_for_mesh(s.triangles);
    return s;
}
}  // namespace tide
