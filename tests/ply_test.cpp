// PLY meshes: values read from ASCII and binary (both byte orders) files written here, a quad
// face triangulated, and errors that name the file (and the header line) with the numbers.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "error.h"
#include "scene/ply_loader.h"
#include "scene/scene.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

struct TempDir {
    fs::path dir = fs::temp_directory_path() / ("tide_ply_" + std::to_string(::getpid()));
    TempDir() { fs::create_directories(dir); }
    ~TempDir() { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(dir / name, std::ios::binary) << bytes;
        return (dir / name).string();
    }
};

// The unit quad in z = 0 as one four-corner face: position, a different unit normal and uv
// per corner.
const float kQuad[4][8] = {{0, 0, 0, 0, 0, 1, 0.1f, 0.2f},
                           {1, 0, 0, 0.6f, 0, 0.8f, 0.9f, 0.2f},
                           {1, 1, 0, 0, 0.6f, 0.8f, 0.9f, 0.7f},
                           {0, 1, 0, -0.6f, 0, 0.8f, 0.1f, 0.7f}};

std::string header(const std::string& format, const std::string& vertices, const char* u,
                   const char* v) {
    return "ply\nformat " + format + " 1.0\ncomment written by ply_test\nelement vertex " +
           vertices +
           "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\n"
           "property float ny\nproperty float nz\nproperty float " +
           u + "\nproperty float " + v +
           "\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
}

template <typename T>
void put(std::string& out, T value, bool big_endian) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if (big_endian) std::reverse(b, b + sizeof(T));  // the tests run on little-endian hosts
    out.append(b, sizeof(T));
}

std::string binary_quad(bool big, const char* u = "s", const char* v = "t") {
    std::string out = header(big ? "binary_big_endian" : "binary_little_endian", "4", u, v);
    for (const auto& vert : kQuad)
        for (float x : vert) put(out, x, big);
    put<uint8_t>(out, 4, big);
    for (int32_t i : {0, 1, 2, 3}) put(out, i, big);
    return out;
}

std::string ascii_quad() {
    std::string out = header("ascii", "4", "u", "v");
    for (const auto& vert : kQuad) {
        for (float x : vert) out += std::to_string(x) + " ";
        out += "\n";
    }
    return out + "4 0 1 2 3\n";
}

// Two triangles covering the quad, facing +z like the face, each corner carrying the normal
// and uv of the quad corner at its position (whichever diagonal Assimp cuts along).
void expect_quad(const MeshData& m) {
    ASSERT_EQ(m.triangles.size(), 2u);
    ASSERT_EQ(m.shading.size(), 2u);
    float area = 0.0f;
    for (size_t t = 0; t < 2; ++t) {
        const float* v = &m.triangles[t].v0x;
        float cross_z = (v[3] - v[0]) * (v[7] - v[1]) - (v[4] - v[1]) * (v[6] - v[0]);
        EXPECT_GT(cross_z, 0.0f) << "triangle " << t << " lost the face's winding";
        area += 0.5f * cross_z;
        for (int k = 0; k < 3; ++k) {
            const float* q = nullptr;
            for (const auto& c : kQuad)
                if (c[0] == v[3 * k] && c[1] == v[3 * k + 1] && c[2] == v[3 * k + 2]) q = c;
            ASSERT_NE(q, nullptr) << "corner " << k << " of triangle " << t << " is no vertex";
            const TriangleShading& sh = m.shading[t];
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(sh.n[k][c], q[3 + c], 1e-6f);
            EXPECT_NEAR(sh.uv[k].x, q[6], 1e-6f);
            EXPECT_NEAR(sh.uv[k].y, q[7], 1e-6f);  // as in the file: no v flip for PLY
        }
    }
    EXPECT_NEAR(area, 1.0f, 1e-6f);
}

std::string error_of(const std::string& path) {
    try {
        load_ply(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(PlyLoader, AsciiWithNormalsAndUVs) {
    TempDir t;
    expect_quad(load_ply(t.write("a.ply", ascii_quad())));
}

TEST(PlyLoader, BinaryLittleEndian) {
    TempDir t;
    std::string quad = binary_quad(false);
    expect_quad(load_ply(t.write("le.ply", quad)));
    // The same with CR LF header lines (the data starts after the LF).
    size_t head = quad.find("end_header\n") + 11;
    std::string crlf;
    for (size_t i = 0; i < head; ++i)
        crlf += quad[i] == '\n' ? std::string("\r\n") : std::string(1, quad[i]);
    expect_quad(load_ply(t.write("le_crlf.ply", crlf + quad.substr(head))));
}

TEST(PlyLoader, BinaryBigEndian) {
    TempDir t;
    expect_quad(load_ply(t.write("be.ply", binary_quad(true, "texture_u", "texture_v"))));
}

TEST(PlyLoader, WithoutNormalsAndUVsShadesFlatWithBarycentricUVs) {
    TempDir t;
    MeshData m = load_ply(t.write("plain.ply",
                                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                  "property float y\nproperty float z\nelement face 1\n"
                                  "property list uchar uint vertex_indices\nend_header\n"
                                  "0 0 0\n2 0 0\n0 3 0\n3 0 1 2\n"));
    ASSERT_EQ(m.triangles.size(), 1u);
    EXPECT_FLOAT_EQ(m.triangles[0].v1x, 2.0f);
    EXPECT_FLOAT_EQ(m.triangles[0].v2y, 3.0f);
    const TriangleShading& sh = m.shading[0];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(sh.n[k], glm::vec3(0.0f));
    EXPECT_EQ(sh.uv[0], glm::vec2(0, 0));
    EXPECT_EQ(sh.uv[1], glm::vec2(1, 0));
    EXPECT_EQ(sh.uv[2], glm::vec2(0, 1));
}

// Faces of no, one or two corners are dropped; a file of triangles and empty faces is not handed
// to Assimp's triangulation, which aborts on it (found by fuzz_ply).
TEST(PlyLoader, FacesWithoutThreeCornersAreDropped) {
    TempDir t;
    const std::string head =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
    MeshData m = load_ply(t.write("empty.ply", head + "0\n3 0 1 2\n0\n2 0 1\n"));
    ASSERT_EQ(m.triangles.size(), 1u);
    EXPECT_FLOAT_EQ(m.triangles[0].v2y, 1.0f);
    m = load_ply(t.write("mixed.ply", head + "0\n4 0 1 2 3\n1 2\n3 0 2 3\n"));
    EXPECT_EQ(m.triangles.size(), 3u);
}

// Mitsuba's vertex_color and face_color: float colours as they are, per corner and per
// triangle, from ASCII and binary files; integer colours and partial colours are errors.
TEST(PlyLoader, ColoursForMeshAttributes) {
    TempDir t;
    const std::string head =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nproperty float red\nproperty float green\nproperty float blue\n"
        "element face 2\nproperty list uchar int vertex_indices\nproperty double r\n"
        "property double g\nproperty double b\nend_header\n";
    MeshData m = load_ply(t.write("c.ply", head + "0 0 0 0.1 0.2 0.3\n1 0 0 0.4 0.5 0.6\n"
                                                  "1 1 0 0.7 0.8 0.9\n0 1 0 1 0 0.5\n"
                                                  "3 0 1 2 0.25 0.5 0.75\n3 0 2 3 0 1 0\n"));
    ASSERT_EQ(m.vertex_color.size(), 6u);
    ASSERT_EQ(m.face_color.size(), 2u);
    EXPECT_FLOAT_EQ(m.vertex_color[1].g, 0.5f);  // triangle 0, corner 1: vertex 1
    EXPECT_FLOAT_EQ(m.vertex_color[5].r, 1.0f);  // triangle 1, corner 2: vertex 3
    EXPECT_FLOAT_EQ(m.face_color[0].b, 0.75f);
    EXPECT_FLOAT_EQ(m.face_color[1].g, 1.0f);
    EXPECT_TRUE(load_ply(t.write("none.ply", ascii_quad())).vertex_color.empty());

    // The same in binary: every value read where it lies.
    std::string bin =
        "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\n"
        "property float y\nproperty float z\nproperty float r\nproperty float g\n"
        "property float b\nelement face 1\nproperty list uchar int vertex_indices\n"
        "property float red\nproperty float green\nproperty float blue\nend_header\n";
    const float v[3][6] = {
        {0, 0, 0, 0.1f, 0.2f, 0.3f}, {1, 0, 0, 0.4f, 0.5f, 0.6f}, {1, 1, 0, 0.7f, 0.8f, 0.9f}};
    for (const auto& row : v)
        for (float x : row) put(bin, x, true);
    put(bin, uint8_t(3), true);
    for (int32_t i : {0, 1, 2}) put(bin, i, true);
    for (float c : {0.3f, 0.2f, 0.1f}) put(bin, c, true);
    m = load_ply(t.write("b.ply", bin));
    ASSERT_EQ(m.vertex_color.size(), 3u);
    EXPECT_FLOAT_EQ(m.vertex_color[2].b, 0.9f);
    EXPECT_FLOAT_EQ(m.face_color.at(0).r, 0.3f);

    std::string e =
        error_of(t.write("int.ply",
                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nproperty uchar red\nend_header\n"));
    EXPECT_NE(e.find("int.ply:7: colour property 'red' is an integer"), std::string::npos) << e;
    e = error_of(t.write("part.ply",
                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nproperty float r\n"
                         "element face 1\nproperty list uchar int vertex_indices\n"
                         "end_header\n0 0 0 1\n1 0 0 1\n1 1 0 1\n3 0 1 2\n"));
    EXPECT_NE(e.find("part.ply:3: element 'vertex' has some colour channels but not all three"),
              std::string::npos)
        << e;
}

// Layouts that Assimp 5.2 misreads (a write past an array, a read past one, a leak) are errors
// before Assimp sees them.
TEST(PlyLoader, RejectsLayoutsAssimpMisreads) {
    TempDir t;
    const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
    const std::string faces = "element face 1\nproperty list uchar int vertex_indices\n";
    std::string e = error_of(t.write("twice.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" +
                                                      xyz + faces + "element vertex 6\n" + xyz +
                                                      "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" +
                                                      std::string(6, '\n')));
    EXPECT_NE(e.find("twice.ply:9: element 'vertex' declared again (first on line 3)"),
              std::string::npos)
        << e;
    e = error_of(
        t.write("texcoord.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + xyz + faces +
                                    "property list uchar float texcoord\nend_header\n0 0 0\n1 0 0\n"
                                    "0 1 0\n1 0 6 0 0 1 0 0 1\n"));
    EXPECT_NE(e.find("texcoord.ply:14: face 0: texcoord list of 6 values for 1 corners"),
              std::string::npos)
        << e;
    // Assimp 5.2 keeps one triangle of a strip: 0 1 2 3 4 would give three.
    e = error_of(
        t.write("strips.ply", "ply\nformat ascii 1.0\nelement vertex 5\n" + xyz +
                                  "element tristrips 1\nproperty list int int vertex_indices\n"
                                  "end_header\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 2 0\n5 0 1 2 3 4\n"));
    EXPECT_NE(e.find("strips.ply:7: element tristrips is not supported"), std::string::npos) << e;
}

// `tide render file.ply`: a grey Lambert mesh with the automatic camera of OBJ files.
TEST(PlyLoader, AsAScene) {
    TempDir t;
    Scene s = load_scene(t.write("quad.ply", binary_quad(false)));
    ASSERT_EQ(s.triangles.size(), 2u);
    ASSERT_EQ(s.shading.size(), 2u);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].type, TIDE_BRDF_LAMBERT);
    EXPECT_FLOAT_EQ(s.materials[0].albedo.r, 0.5f);
    EXPECT_EQ(s.material_of, std::vector<uint32_t>(2, 0u));
    EXPECT_FLOAT_EQ(s.camera.target.x, 0.5f);
    EXPECT_FLOAT_EQ(s.camera.target.y, 0.5f);
    EXPECT_GT(s.camera.position.z, 1.0f);
    EXPECT_EQ(s.name, "quad.ply");
}

TEST(PlyLoader, ErrorsNameFileAndNumbers) {
    TempDir t;
    std::string e = error_of((t.dir / "missing.ply").string());
    EXPECT_NE(e.find("missing.ply: cannot read PLY: no such file"), std::string::npos) << e;

    e = error_of(t.write("magic.ply", "plx\nformat ascii 1.0\nend_header\n"));
    EXPECT_NE(e.find("magic.ply:1: not a PLY file"), std::string::npos) << e;

    e = error_of(t.write("format.ply", "ply\nformat binary 1.0\nend_header\n"));
    EXPECT_NE(e.find("format.ply:2: bad format line 'format binary 1.0'"), std::string::npos) << e;
    e = error_of(t.write("version.ply", "ply\nformat ascii 2.0\nend_header\n"));
    EXPECT_NE(e.find("version.ply:2: bad format line"), std::string::npos) << e;

    e = error_of(t.write("keyword.ply", "ply\nformat ascii 1.0\nelemnt vertex 3\nend_header\n"));
    EXPECT_NE(e.find("keyword.ply:3: unknown header line 'elemnt vertex 3'"), std::string::npos)
        << e;

    // Cut inside the face's index list: the fixed-size vertices are all there.
    std::string quad = binary_quad(false);
    e = error_of(t.write("trunc.ply", quad.substr(0, quad.size() - 3)));
    EXPECT_NE(e.find("trunc.ply: truncated binary data: element 'face' 0 of 1 runs past the end "
                     "of the file (" +
                     std::to_string(quad.size() - 3) + " bytes)"),
              std::string::npos)
        << e;
    // Cut inside the vertices: the declared count does not fit.
    size_t head = header("binary_little_endian", "4", "s", "t").size();
    e = error_of(t.write("short.ply", quad.substr(0, head + 40)));
    EXPECT_NE(e.find("short.ply:4: element 'vertex' declares 4 entries"), std::string::npos) << e;
    EXPECT_NE(e.find("only 40 bytes follow the header"), std::string::npos) << e;

    // A 1 kB file declaring 10^9 vertices is rejected from its header, before any allocation.
    std::string huge = header("binary_little_endian", "1000000000", "s", "t");
    size_t data = 1024 - huge.size();
    huge.resize(1024, '\0');
    e = error_of(t.write("huge.ply", huge));
    EXPECT_NE(e.find("huge.ply:4: element 'vertex' declares 1000000000 entries, which need at "
                     "least 32000000000 bytes"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("only " + std::to_string(data) + " bytes follow the header"),
              std::string::npos)
        << e;

    // ASCII: a list longer than its line.
    std::string text = ascii_quad();
    text.replace(text.rfind("4 0 1 2 3"), 9, "9 0 1 2 3");
    e = error_of(t.write("list.ply", text));
    EXPECT_NE(e.find("list.ply:20: element 'face' 0: list of 9 values, but the line holds only 4"),
              std::string::npos)
        << e;

    // A NaN position, binary and ASCII.
    std::string nan = binary_quad(false);
    float q = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&nan[head + 2 * 32 + 4], &q, 4);  // vertex 2, y
    e = error_of(t.write("nan.ply", nan));
    EXPECT_NE(e.find("nan.ply: vertex 2 is not finite"), std::string::npos) << e;
    text = ascii_quad();
    text.replace(text.find("\n1.000000 1.000000") + 1, 8, "nan");
    e = error_of(t.write("nan_ascii.ply", text));
    EXPECT_NE(e.find("nan_ascii.ply: vertex 2 is not finite"), std::string::npos) << e;

    e = error_of(t.write("float.ply",
                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nelement face 1\n"
                         "property list uchar float vertex_indices\nend_header\n"
                         "0 0 0\n1 0 0\n0 1 0\n3 0 1 nan\n"));
    EXPECT_NE(e.find("float.ply:7: element face: list 'vertex_indices' must hold integers"),
              std::string::npos)
        << e;

    e = error_of(t.write("index.ply",
                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nelement face 1\n"
                         "property list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"));
    EXPECT_NE(e.find("index.ply: face 0 refers to vertex 7, but there are 3 vertices"),
              std::string::npos)
        << e;

    e = error_of(t.write("noface.ply",
                         "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                         "property float y\nproperty float z\nend_header\n0 0 0\n"));
    EXPECT_NE(e.find("noface.ply: no faces"), std::string::npos) << e;
    e = error_of(t.write("lines.ply",
                         "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                         "property float y\nproperty float z\nelement face 1\n"
                         "property list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n1 0 0\n2 0 1\n"));
    EXPECT_NE(e.find("lines.ply: no faces (no face has three vertices)"), std::string::npos) << e;
}
}  // namespace
}  // namespace tide
