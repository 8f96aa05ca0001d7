#include "scene/obj_loader.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <sstream>

#include "error.h"
#include "scene/materials.h"
#include "scene/mesh.h"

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
// A device or a pipe (an OBJ file, or an MTL file it names) could be read forever.
void check_regular_files(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw Error(path + ": cannot read OBJ: not a regular file");
    std::ifstream f(path);
    for (std::string line; std::getline(f, line);) {
        size_t i = line.find_first_not_of(" \t");
        if (i == std::string::npos || line.compare(i, 6, "mtllib") != 0 || i + 6 >= line.size() ||
            !std::isspace(static_cast<unsigned char>(line[i + 6])))
            continue;
        std::istringstream names(line.substr(i + 7));
        for (std::string name; names >> name;) {
            fs::path mtl = fs::path(path).parent_path() / name;
            if (fs::exists(mtl, ec) && !fs::is_regular_file(mtl, ec))
                throw Error(path + ": mtllib " + name + " is not a regular file");
        }
    }
}

// tinyobjloader reads a number it cannot parse ("nan", "inf", "1e999", a typo) as 0, which
// would silently move the vertex: every number of the v, vn and vt lines is checked here first.
void check_numbers(const std::string& path) {
    std::ifstream f(path);
    int line_no = 0;
    size_t seen_v = 0, seen_vn = 0, seen_vt = 0;
    for (std::string line; std::getline(f, line);) {
        ++line_no;
        std::istringstream in(line);
        std::string key, tok;
        in >> key;
        size_t* seen = key == "v"    ? &seen_v
                       : key == "vn" ? &seen_vn
                       : key == "vt" ? &seen_vt
                                     : nullptr;
        if (!seen) continue;
        ++*seen;
        const char* what = key == "v" ? "vertex" : key == "vn" ? "normal" : "texture coordinate";
        while (in >> tok && tok[0] != '#') {
            char* end = nullptr;
            double x = std::strtod(tok.c_str(), &end);
            if (end == tok.c_str() || *end != '\0')
                throw Error(where(path, line_no) + ": '" + tok + "' is not a number");
            if (!std::isfinite(x) || std::fabs(x) > 3.4028234663852886e38)
                throw Error(where(path, line_no) + ": " + what + " " + std::to_string(*seen) +
                            " is not finite ('" + tok + "')");
        }
    }
}

// Parses an OBJ file with tinyobjloader, triangulated, and checks what would silently change
// the image: rejected face indices and non-finite vertices, normals and texture coordinates.
void read_obj(const std::string& path, tinyobj::ObjReader& reader) {
    check_regular_files(path);
    check_numbers(path);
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
    auto check = [&](const std::vector<tinyobj::real_t>& v, int dim, const char* prefix,
                     const char* what) {
        for (size_t i = 0; i < v.size() / dim; ++i)
            for (int k = 0; k < dim; ++k)
                if (!std::isfinite(v[dim * i + k]))
                    throw Error(where(path, line_of_nth(path, prefix, i)) + ": " + what + " " +
                                std::to_string(i + 1) + " is not finite");
    };
    check(attrib.vertices, 3, "v ", "vertex");
    check(attrib.normals, 3, "vn ", "normal");
    check(attrib.texcoords, 2, "vt ", "texture coordinate");
}

// Calls f(triangle, shading, material id or -1) for every triangle, in file order. A face's
// normals are used only where all three corners have one (else zero: the geometric normal),
// and so are its texture coordinates (else barycentric); `flip_v` maps v to 1 - v.
template <typename F>
void for_each_triangle(const tinyobj::ObjReader& reader, const std::string& path, bool flip_v,
                       F f) {
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    // tinyobjloader warns about indices out of range (an error in read_obj); checked again here
    // because a wrong index would read outside its arrays.
    auto in_range = [&](int i, size_t n, int dim) {
        if (i < -1 || (i >= 0 && static_cast<size_t>(i) >= n / dim))
            throw Error(path + ": a face refers to an index beyond the file's data");
        return i >= 0;
    };
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const auto& idx = shape.mesh.indices;
        for (size_t k = 0; k + 2 < idx.size(); k += 3) {
            Triangle t;
            TriangleShading sh;
            float* v = &t.v0x;
            bool normals = true, uvs = true;
            for (int j = 0; j < 3; ++j) {
                const tinyobj::index_t& i = idx[k + j];
                if (i.vertex_index < 0 || !in_range(i.vertex_index, attrib.vertices.size(), 3))
                    throw Error(path + ": a face has a corner without a vertex");
                for (int c = 0; c < 3; ++c) v[3 * j + c] = attrib.vertices[3 * i.vertex_index + c];
                if (in_range(i.normal_index, attrib.normals.size(), 3))
                    sh.n[j] = glm::make_vec3(&attrib.normals[3 * i.normal_index]);
                else
                    normals = false;
                if (in_range(i.texcoord_index, attrib.texcoords.size(), 2)) {
                    sh.uv[j] = glm::make_vec2(&attrib.texcoords[2 * i.texcoord_index]);
                    if (flip_v) sh.uv[j].y = 1.0f - sh.uv[j].y;
                } else {
                    uvs = false;
                }
            }
            const TriangleShading defaults;
            if (!normals) std::copy(defaults.n, defaults.n + 3, sh.n);
            if (!uvs) std::copy(defaults.uv, defaults.uv + 3, sh.uv);
            clean_normals(sh);
            f(t, sh, shape.mesh.material_ids.empty() ? -1 : shape.mesh.material_ids[k / 3]);
        }
    }
}
}  // namespace

MeshData load_obj_mesh(const std::string& path, bool flip_tex_coords) {
    tinyobj::ObjReader reader;
    read_obj(path, reader);
    MeshData mesh;
    for_each_triangle(reader, path, flip_tex_coords,
                      [&](const Triangle& t, const TriangleShading& sh, int) {
                          mesh.triangles.push_back(t);
                          mesh.shading.push_back(sh);
                      });
    if (mesh.triangles.empty()) throw Error(path + ": no faces");
    // Vertices as Mitsuba's obj shape keys them: by position, texture and normal index.
    std::map<std::array<int, 3>, uint32_t> ids;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const auto& idx = shape.mesh.indices;
        for (size_t k = 0; k + 2 < idx.size(); k += 3)
            for (size_t j = k; j < k + 3; ++j) {
                std::array<int, 3> key = {idx[j].vertex_index, idx[j].texcoord_index,
                                          idx[j].normal_index};
                auto it = ids.emplace(key, static_cast<uint32_t>(ids.size())).first;
                mesh.vertex_ids.push_back(it->second);
            }
    }
    if (mesh.vertex_ids.size() != 3 * mesh.triangles.size()) mesh.vertex_ids.clear();
    return mesh;
}

Scene load_obj(const std::string& path) {
    tinyobj::ObjReader reader;
    read_obj(path, reader);
    Scene s;
    s.name = std::filesystem::path(path).filename().string();
    const std::vector<tinyobj::material_t>& mats = reader.GetMaterials();
    for (const tinyobj::material_t& m : mats) s.add_material(convert(m, path));
    uint32_t fallback = UINT32_MAX;
    // v flipped, as Mitsuba's obj default: OBJ's v points up, the textures' v = 0 is the top row.
    for_each_triangle(reader, path, true,
                      [&](const Triangle& t, const TriangleShading& sh, int mi) {
                          if (mi < 0 || static_cast<size_t>(mi) >= mats.size()) {
                              if (fallback == UINT32_MAX)
                                  fallback = s.add_material(lambert("default", glm::vec3(0.5f)));
                              mi = static_cast<int>(fallback);
                          }
                          s.triangles.push_back(t);
                          s.material_of.push_back(static_cast<uint32_t>(mi));
                          s.shading.push_back(sh);
                      });
    if (s.triangles.empty()) throw Error(path + ": no faces");
    s.camera = camera_for_mesh(s.triangles);
    return s;
}
}  // namespace tide
