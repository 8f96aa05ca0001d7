// Mitsuba's serialized meshes (host/scene/serialized_loader.h) and the vertex normals Mitsuba
// computes for mesh files without them (host/scene/mesh.h, angle_weighted_normals).
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "error.h"
#include "scene/mesh.h"
#include "scene/serialized_loader.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

template <typename T>
void put(std::string& s, T v) {
    s.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// One mesh of the format (version 4): header, then the zlib stream of flags, name, counts,
// positions (float), optional normals, uint32 indices.
std::string mesh_bytes(const std::vector<float>& pos, const std::vector<uint32_t>& idx,
                       const std::vector<float>& normals = {}) {
    std::string raw;
    put<uint32_t>(raw, 0x1000u | (normals.empty() ? 0u : 1u));
    raw += "m";
    raw += '\0';
    put<uint64_t>(raw, pos.size() / 3);
    put<uint64_t>(raw, idx.size() / 3);
    for (float v : pos) put(raw, v);
    for (float v : normals) put(raw, v);
    for (uint32_t i : idx) put(raw, i);
    std::string z(compressBound(raw.size()), '\0');
    uLongf len = z.size();
    compress(reinterpret_cast<Bytef*>(z.data()), &len, reinterpret_cast<const Bytef*>(raw.data()),
             raw.size());
    z.resize(len);
    std::string out;
    put<uint16_t>(out, 0x041C);
    put<uint16_t>(out, 4);
    return out + z;
}

std::string write(const std::string& name, const std::string& bytes) {
    fs::path p = fs::temp_directory_path() / ("tide_ser_" + std::to_string(::getpid()) + name);
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
}

std::string error_of(const std::string& path, int index = 0) {
    try {
        load_serialized(path, index);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

const std::vector<float> kTri = {0, 0, 0, 1, 0, 0, 0, 1, 0};
const std::vector<float> kQuad = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0};

TEST(Serialized, ReadsTheMeshOfItsIndex) {
    std::string a = mesh_bytes(kTri, {0, 1, 2}, {0, 0, 1, 0, 0, 2, 0, 0, 3});
    std::string b = mesh_bytes(kQuad, {0, 1, 2, 0, 2, 3});
    std::string file = a + b;
    put<uint64_t>(file, 0);
    put<uint64_t>(file, a.size());
    put<uint32_t>(file, 2);
    std::string path = write("two.serialized", file);
    MeshData m0 = load_serialized(path, 0), m1 = load_serialized(path, 1);
    ASSERT_EQ(m0.triangles.size(), 1u);
    EXPECT_EQ(m0.triangles[0].v1x, 1.0f);
    EXPECT_EQ(m0.shading[0].n[1], glm::vec3(0, 0, 1));  // normals made unit
    ASSERT_EQ(m1.triangles.size(), 2u);
    EXPECT_EQ(m1.triangles[1].v1x, 2.0f);
    EXPECT_EQ(m1.triangles[1].v1y, 2.0f);
    EXPECT_EQ(m1.shading[1].n[0], glm::vec3(0.0f));  // none in the file
    EXPECT_NE(error_of(path, 2).find("shape_index 2 out of range (the file has 2 meshes)"),
              std::string::npos);
    fs::remove(path);
}

TEST(Serialized, BadFilesAreErrorsNamingTheFile) {
    std::string good = mesh_bytes(kTri, {0, 1, 2});
    struct Bad {
        std::string bytes, message;
    } cases[] = {
        {"hello", "not a Mitsuba serialized file"},
        {good.substr(0, 2) + std::string("\x09\x00", 2) + good.substr(4), "version 9"},
        {good.substr(0, good.size() - 6), "the compressed data ends early"},
        {good.substr(0, 4) + std::string(40, '\x55'), "corrupt compressed data"},
        {mesh_bytes(kTri, {0, 1, 7}), "triangle 0 uses vertex 7 of 3"},
        {mesh_bytes({0, 0, 0, 1, 0, 0, 0, NAN, 0}, {0, 1, 2}), "a non-finite position"},
        {mesh_bytes({}, {}), "an empty mesh"},
    };
    for (const Bad& c : cases) {
        std::string path = write("bad.serialized", c.bytes);
        std::string e = error_of(path);
        EXPECT_NE(e.find(path + ": serialized mesh: "), std::string::npos) << e;
        EXPECT_NE(e.find(c.message), std::string::npos) << e;
        fs::remove(path);
    }
    // A table entry far past the end (where offset + 4 wraps: found by fuzz_serialized).
    std::string wrap = good;
    put<uint64_t>(wrap, 0);
    put<uint64_t>(wrap, ~0ull);
    put<uint32_t>(wrap, 2);
    std::string wrap_path = write("wrap.serialized", wrap);
    EXPECT_NE(error_of(wrap_path, 1).find("a mesh offset lies past the end"), std::string::npos)
        << error_of(wrap_path, 1);
    fs::remove(wrap_path);
    // Counts that the file cannot hold are refused before anything is allocated.
    std::string raw;
    put<uint32_t>(raw, 0x1000u);
    raw += '\0';
    put<uint64_t>(raw, 1ull << 40);
    put<uint64_t>(raw, 1);
    std::string z(compressBound(raw.size()), '\0');
    uLongf len = z.size();
    compress(reinterpret_cast<Bytef*>(z.data()), &len, reinterpret_cast<const Bytef*>(raw.data()),
             raw.size());
    z.resize(len);
    std::string huge = std::string("\x1c\x04\x04\x00", 4) + z;
    std::string path = write("huge.serialized", huge);
    EXPECT_NE(error_of(path).find("cannot fit in a file of"), std::string::npos) << error_of(path);
    fs::remove(path);
}

// An octahedron's vertex normals by Mitsuba's rule: every vertex sees four faces at equal
// angles, so its normal points along its position. The control: with a vertex of its own, a
// corner keeps its face's normal.
TEST(MeshNormals, AngleWeightedNormalsOfAnOctahedron) {
    const glm::vec3 v[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                         {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    std::vector<Triangle> tris;
    std::vector<uint32_t> ids;
    for (const auto& t : f) {
        tris.push_back({v[t[0]].x, v[t[0]].y, v[t[0]].z, v[t[1]].x, v[t[1]].y, v[t[1]].z, v[t[2]].x,
                        v[t[2]].y, v[t[2]].z});
        ids.insert(ids.end(), {uint32_t(t[0]), uint32_t(t[1]), uint32_t(t[2])});
    }
    std::vector<TriangleShading> sh(tris.size());
    angle_weighted_normals(tris, ids, sh);
    for (size_t i = 0; i < tris.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            glm::vec3 n = sh[i].n[k], p = v[f[i][k]];
            EXPECT_NEAR(glm::length(n - p), 0.0f, 1e-6f) << "face " << i << " corner " << k;
        }
    ids[2] = 6;  // face 0's top corner: a vertex of its own (as a file that repeats it)
    angle_weighted_normals(tris, ids, sh);
    glm::vec3 face0 = glm::normalize(glm::vec3(1, 1, 1));
    EXPECT_NEAR(glm::length(sh[0].n[2] - face0), 0.0f, 1e-6f);
    EXPECT_GT(glm::length(sh[1].n[2] - face0), 0.1f);  // face 1's top keeps the shared normal
    // A face whose corners are all its own keeps the geometric normal (zero normals).
    for (uint32_t k = 0; k < 3; ++k) ids[k] = 10 + k;
    angle_weighted_normals(tris, ids, sh);
    for (const glm::vec3& n : sh[0].n) EXPECT_EQ(n, glm::vec3(0.0f));
}
}  // namespace
}  // namespace tide
