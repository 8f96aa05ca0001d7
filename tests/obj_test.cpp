// OBJ/MTL loading: values mapped as documented in host/scene/obj_loader.h, and errors that
// name the file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "error.h"
#include "scene/obj_loader.h"
#include "scene/scene.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

struct TempDir {
    fs::path dir = fs::temp_directory_path() / ("tide_obj_" + std::to_string(::getpid()));
    TempDir() { fs::create_directories(dir); }
    ~TempDir() { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    }
};

const char* kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

std::string error_of(const std::string& path) {
    try {
        load_scene(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(ObjLoader, MapsMaterialsAsDocumented) {
    TempDir t;
    t.write("m.mtl",
            "newmtl matte\nillum 1\nKd 0.2 0.3 0.4\nKs 0.5 0.5 0.5\n"
            "newmtl glossy\nillum 2\nKd 0.3 0.2 0.1\nKs 0.6 0.7 0.8\nNs 42\n"
            "newmtl lamp\nillum 1\nKd 0 0 0\nKe 5 6 7\n"
            "newmtl chrome\nillum 3\nKd 0 0 0\nKs 0.9 0.8 0.7\n"
            "newmtl glass\nillum 7\nNi 1.33\n");
    std::string obj = t.write("s.obj", std::string("mtllib m.mtl\n") + kQuad +
                                           "usemtl matte\nf 1 2 3 4\nusemtl glossy\nf 1 2 3\n"
                                           "usemtl lamp\nf 1 3 4\nusemtl chrome\nf 2 3 4\n"
                                           "usemtl glass\nf 1 2 4\n");
    Scene s = load_scene(obj);
    ASSERT_EQ(s.triangles.size(), 6u);  // the quad is triangulated
    ASSERT_EQ(s.materials.size(), 5u);
    const SceneMaterial &matte = s.materials[0], &glossy = s.materials[1], &lamp = s.materials[2],
                        &chrome = s.materials[3], &glass = s.materials[4];
    EXPECT_EQ(matte.type, TIDE_BRDF_LAMBERT);
    EXPECT_FLOAT_EQ(matte.albedo.b, 0.4f);
    EXPECT_EQ(glossy.type, TIDE_BRDF_PHONG);
    EXPECT_FLOAT_EQ(glossy.albedo.r, 0.3f);
    EXPECT_FLOAT_EQ(glossy.specular.b, 0.8f);
    EXPECT_FLOAT_EQ(glossy.exponent, 42.0f);
    EXPECT_EQ(lamp.type, TIDE_BRDF_LAMBERT);
    EXPECT_FLOAT_EQ(lamp.emission.g, 6.0f);
    EXPECT_EQ(chrome.type, TIDE_BRDF_MIRROR);
    EXPECT_FLOAT_EQ(chrome.specular.r, 0.9f);
    EXPECT_EQ(glass.type, TIDE_BRDF_DIELECTRIC);
    EXPECT_FLOAT_EQ(glass.ior, 1.33f);
    EXPECT_EQ(s.material_of[0], 0u);
    EXPECT_EQ(s.material_of[2], 1u);
    EXPECT_EQ(s.material_of[5], 4u);
    // The camera looks at the centre of the bounding box from its +z side.
    EXPECT_FLOAT_EQ(s.camera.target.x, 0.5f);
    EXPECT_GT(s.camera.position.z, 1.0f);
}

TEST(ObjLoader, FacesWithoutMaterialAreGreyLambert) {
    TempDir t;
    Scene s = load_scene(t.write("s.obj", std::string(kQuad) + "f 1 2 3\n"));
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].type, TIDE_BRDF_LAMBERT);
    EXPECT_FLOAT_EQ(s.materials[0].albedo.g, 0.5f);
}

TEST(ObjLoader, BadInputNamesFileAndLine) {
    TempDir t;
    t.write("bad.mtl", "# comment\nnewmtl hot\nKd 0.7 0.7 0.7\nKs 0.5 0.5 0.5\nillum 2\n");
    std::string e = error_of(
        t.write("a.obj", std::string("mtllib bad.mtl\n") + kQuad + "usemtl hot\nf 1 2 3\n"));
    EXPECT_NE(e.find("bad.mtl:2: material 'hot': Kd + Ks above 1"), std::string::npos) << e;

    e = error_of(t.write("nan.obj", "v 0 0 0\nv 1 0 0\nv 1e999 1 0\nf 1 2 3\n"));
    EXPECT_NE(e.find("nan.obj:3: vertex 3 is not finite"), std::string::npos) << e;

    e = error_of(t.write("empty.obj", "v 0 0 0\n# no faces\n"));
    EXPECT_NE(e.find("empty.obj: no faces"), std::string::npos) << e;

    e = error_of(t.write("range.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n"));
    EXPECT_NE(e.find("range.obj: Vertex indices out of bounds (line 3.)"), std::string::npos) << e;

    e = error_of(t.write("scene.xyz", "hello\n"));
    EXPECT_NE(e.find("unsupported scene file format '.xyz'"), std::string::npos) << e;
}
// vn and vt per corner into TriangleShading; faces lacking them get the geometric normal (zero)
// and barycentric uv; v is flipped unless asked not to.
TEST(ObjLoader, VertexNormalsAndTextureCoordinates) {
    TempDir t;
    std::string obj = t.write("n.obj", std::string(kQuad) +
                                           "vn 0 0 2\nvn 0.6 0 0.8\nvn 0 -3 4\n"
                                           "vt 0.1 0.2\nvt 0.9 0.25\nvt 0.5 1\n"
                                           "f 1/1/1 2/2/2 3/3/3\n"  // all three
                                           "f 1/1 3/2 4/3\n"        // uv only
                                           "f 1//1 2//2 4\n"        // a corner without vn
                                           "f 1 2 4\n");            // neither
    for (bool flip : {false, true}) {
        MeshData m = load_obj_mesh(obj, flip);
        ASSERT_EQ(m.triangles.size(), 4u);
        ASSERT_EQ(m.shading.size(), 4u);
        const TriangleShading &all = m.shading[0], &uv = m.shading[1], &part = m.shading[2],
                              &none = m.shading[3];
        // Normalized: (0, 0, 2) -> (0, 0, 1), (0, -3, 4) -> (0, -0.6, 0.8).
        EXPECT_EQ(all.n[0], glm::vec3(0, 0, 1));
        EXPECT_NEAR(all.n[1].x, 0.6f, 1e-6f);
        EXPECT_NEAR(all.n[2].y, -0.6f, 1e-6f);
        EXPECT_NEAR(all.n[2].z, 0.8f, 1e-6f);
        float v0 = flip ? 0.8f : 0.2f, v1 = flip ? 0.75f : 0.25f, v2 = flip ? 0.0f : 1.0f;
        EXPECT_NEAR(all.uv[0].x, 0.1f, 1e-6f);
        EXPECT_NEAR(all.uv[0].y, v0, 1e-6f);
        EXPECT_NEAR(all.uv[1].x, 0.9f, 1e-6f);
        EXPECT_NEAR(all.uv[1].y, v1, 1e-6f);
        EXPECT_NEAR(all.uv[2].y, v2, 1e-6f);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(uv.n[k], glm::vec3(0.0f));
        EXPECT_NEAR(uv.uv[1].x, 0.9f, 1e-6f);  // corner 3/2 takes vt 2
        EXPECT_NEAR(uv.uv[2].y, v2, 1e-6f);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(part.n[k], glm::vec3(0.0f));
        const TriangleShading defaults;
        for (const TriangleShading* sh : {&part, &none})
            for (int k = 0; k < 3; ++k) EXPECT_EQ(sh->uv[k], defaults.uv[k]);
        EXPECT_FLOAT_EQ(m.triangles[1].v2y, 1.0f);  // positions as before
    }
    // As a whole scene, v is flipped as Mitsuba's obj default.
    Scene s = load_scene(obj);
    ASSERT_EQ(s.shading.size(), 4u);
    EXPECT_NEAR(s.shading[0].uv[0].y, 0.8f, 1e-6f);
    EXPECT_EQ(s.shading[0].n[0], glm::vec3(0, 0, 1));
}

TEST(ObjLoader, NonFiniteNormalOrTextureCoordinateNamesLine) {
    TempDir t;
    std::string e = error_of(
        t.write("vn.obj", std::string(kQuad) + "vn 0 0 1\nvn 0 1e999 1\nf 1//1 2//2 3//2\n"));
    EXPECT_NE(e.find("vn.obj:6: normal 2 is not finite"), std::string::npos) << e;
    e = error_of(t.write("vt.obj", std::string(kQuad) + "vt -1e999 0\nf 1/1 2/1 3/1\n"));
    EXPECT_NE(e.find("vt.obj:5: texture coordinate 1 is not finite"), std::string::npos) << e;
    e = error_of(t.write("vnrange.obj", std::string(kQuad) + "vn 0 0 1\nf 1//1 2//1 3//4\n"));
    EXPECT_NE(e.find("vnrange.obj: Vertex normal indices out of bounds"), std::string::npos) << e;
}
}  // namespace
}  // namespace tide
