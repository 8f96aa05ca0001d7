// Mitsuba 3 XML scenes: parsed values (not only that loading succeeds) and errors that name
// the file, the line and the element.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <cmath>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>

#include "error.h"
#include "render/render.h"
#include "scene/scene.h"
#include "test_util.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

std::string write_xml(const std::string& name, const std::string& text) {
    fs::path p = fs::temp_directory_path() / ("tide_xml_" + std::to_string(::getpid()) + name);
    std::ofstream(p) << text;
    return p.string();
}

std::string error_of(const std::string& xml, const std::map<std::string, std::string>& d = {}) {
    std::string path = write_xml("err.xml", xml);
    try {
        load_scene(path, d);
    } catch (const Error& e) {
        fs::remove(path);
        return e.what();
    }
    fs::remove(path);
    return "";
}

const char* kScene = R"(<scene version="3.0.0">
    <default name="spp" value="32"/>
    <default name="rough" value="0.3"/>
    <integrator type="path">
        <integer name="max_depth" value="7"/>
        <integer name="rr_depth" value="3"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <string name="fov_axis" value="y"/>
        <transform name="to_world">
            <lookat origin="0, 1, -5" target="0, 1, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
            <integer name="seed" value="9"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="320"/>
            <integer name="height" value="240"/>
        </film>
    </sensor>
    <bsdf type="twosided" id="white">
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="2"/>
            <translate x="1" y="0" z="3"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"/>
        <emitter type="area"><rgb name="radiance" value="5, 6, 7"/></emitter>
    </shape>
    <shape type="cube">
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha_u" value="$rough"/>
            <float name="alpha_v" value="0.05"/>
            <string name="material" value="Au"/>
        </bsdf>
    </shape>
    <shape type="cube"><bsdf type="dielectric"><float name="int_ior" value="1.33"/><float name="ext_ior" value="1"/></bsdf></shape>
    <shape type="cube"><bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.2"/><float name="alpha" value="0.2"/></bsdf></shape>
    <shape type="cube"><bsdf type="phong"><rgb name="diffuse_reflectance" value="0.3"/><rgb name="specular_reflectance" value="0.6"/><float name="exponent" value="80"/></bsdf></shape>
    <shape type="cube"><bsdf type="blinnphong"><string name="material" value="Cu"/><float name="exponent" value="500"/></bsdf></shape>
    <shape type="cube"><bsdf type="conductor"><spectrum name="specular_reflectance" value="0.9"/></bsdf></shape>
</scene>
)";

TEST(MitsubaLoader, ParsesValues) {
    std::string path = write_xml("ok.xml", kScene);
    Scene s = load_scene(path, {{"rough", "0.4"}});  // -D wins over <default>
    fs::remove(path);
    EXPECT_EQ(s.max_depth, 7u);
    EXPECT_EQ(s.rr_depth, 3u);
    EXPECT_EQ(s.spp, 32u);
    EXPECT_EQ(s.seed, 9);
    EXPECT_EQ(s.width, 320);
    EXPECT_EQ(s.height, 240);
    EXPECT_FLOAT_EQ(s.camera.vfov_deg, 45.0f);
    EXPECT_NEAR(s.camera.position.z, -5.0f, 1e-6f);
    EXPECT_NEAR(s.camera.target.z, -4.0f, 1e-6f);  // one unit along the view direction
    ASSERT_EQ(s.triangles.size(), 2u + 2u + 6u * 12u);
    // First rectangle: scaled by 2, then translated: x in [-1, 3], z = 3.
    const Triangle& t = s.triangles[0];
    EXPECT_FLOAT_EQ(t.v0x, -1.0f);
    EXPECT_FLOAT_EQ(t.v0z, 3.0f);
    EXPECT_FLOAT_EQ(s.triangles[0].v1x, 3.0f);
    ASSERT_EQ(s.materials.size(), 8u);
    EXPECT_EQ(s.materials[0].type, TIDE_BRDF_LAMBERT);
    EXPECT_FLOAT_EQ(s.materials[0].albedo.g, 0.6f);
    EXPECT_FLOAT_EQ(s.materials[1].emission.b, 7.0f);
    // The flipped rectangle faces -z: normal of (v1 - v0) x (v2 - v0).
    const Triangle& e = s.triangles[2];
    float nz = (e.v1x - e.v0x) * (e.v2y - e.v0y) - (e.v1y - e.v0y) * (e.v2x - e.v0x);
    EXPECT_LT(nz, 0.0f);
    EXPECT_EQ(s.materials[2].type, TIDE_BRDF_ROUGH_CONDUCTOR);
    EXPECT_FLOAT_EQ(s.materials[2].alpha_x, 0.4f);
    EXPECT_FLOAT_EQ(s.materials[2].alpha_y, 0.05f);
    EXPECT_EQ(s.materials[2].flags & TIDE_BRDF_F_BECKMANN, 0u);
    EXPECT_NEAR(s.materials[2].eta.b, 1.442f, 1e-6f);  // gold
    EXPECT_EQ(s.materials[3].type, TIDE_BRDF_DIELECTRIC);
    EXPECT_FLOAT_EQ(s.materials[3].ior, 1.33f);
    EXPECT_EQ(s.materials[4].type, TIDE_BRDF_ROUGH_PLASTIC);
    EXPECT_FLOAT_EQ(s.materials[4].alpha_x, 0.2f);
    EXPECT_EQ(s.materials[5].type, TIDE_BRDF_PHONG);
    EXPECT_FLOAT_EQ(s.materials[5].exponent, 80.0f);
    EXPECT_FLOAT_EQ(s.materials[5].specular.r, 0.6f);
    EXPECT_EQ(s.materials[6].type, TIDE_BRDF_BLINN_PHONG);
    EXPECT_NEAR(s.materials[6].specular.g, 0.64f, 1e-6f);  // copper F0
    EXPECT_EQ(s.materials[7].type, TIDE_BRDF_MIRROR);
    EXPECT_FLOAT_EQ(s.materials[7].specular.r, 0.9f);
}

TEST(MitsubaLoader, ErrorsNameFileLineAndElement) {
    std::string e = error_of("<scene version=\"3.0.0\">\n  <shape type=\"teapot\"/>\n</scene>\n");
    EXPECT_NE(e.find("err.xml:2: <shape type=\"teapot\">: unsupported shape"), std::string::npos)
        << e;
    e = error_of(
        "<scene version=\"3.0.0\">\n<shape type=\"cube\">\n<ref id=\"nope\"/></shape></scene>");
    EXPECT_NE(e.find(":3: <ref>: no bsdf with id 'nope'"), std::string::npos) << e;
    e = error_of(
        "<scene version=\"3.0.0\"><sensor type=\"perspective\">\n<float name=\"fov\" "
        "value=\"abc\"/></sensor></scene>");
    EXPECT_NE(e.find(":2: <float>: 'abc' is not a finite number"), std::string::npos) << e;
    e = error_of(
        "<scene version=\"3.0.0\"><sensor type=\"perspective\">\n<float name=\"fov\" "
        "value=\"$f\"/></sensor></scene>");
    EXPECT_NE(e.find("$f has no <default> and no -D value"), std::string::npos) << e;
    e = error_of("<scene version=\"3.0.0\">\n<shape type=\"cube\">\n<bsdf type=\"diffuse\">");
    EXPECT_NE(e.find("XML error"), std::string::npos) << e;  // truncated
    e = error_of(
        "<scene version=\"3.0.0\">\n<shape type=\"obj\"><string name=\"filename\" "
        "value=\"missing.obj\"/></shape></scene>");
    EXPECT_NE(e.find(":2: <shape type=\"obj\">: mesh file"), std::string::npos) << e;
    e = error_of(
        "<scene version=\"3.0.0\">\n<shape type=\"cube\"><bsdf type=\"phong\"><rgb "
        "name=\"diffuse_reflectance\" value=\"0.6\"/><rgb name=\"specular_reflectance\" "
        "value=\"0.6\"/></bsdf></shape></scene>");
    EXPECT_NE(e.find("above 1 creates energy"), std::string::npos) << e;
    e = error_of(
        "<scene version=\"3.0.0\">\n<shape type=\"cube\"><transform name=\"to_world\">\n"
        "<translate x=\"\"/></transform></shape></scene>");
    EXPECT_NE(e.find(":3: <translate>: x: one number expected"), std::string::npos) << e;
    e = error_of("<scene version=\"3.0.0\">\n<emitter type=\"point\"/></scene>");
    EXPECT_NE(e.find(":2: <emitter type=\"point\">: unsupported element"), std::string::npos) << e;
}
}  // namespace
}  // namespace tide

namespace tide {
namespace {
// scenes/cornell-box.xml and the built-in Cornell box give the same image, bitwise.
TEST(MitsubaLoader, XmlCornellBoxRendersBitwiseLikeTheBuiltIn) {
    Scene xml = load_scene(TIDE_SCENE_DIR "/cornell-box.xml");
    Scene builtin = load_scene("cornell");
    ASSERT_EQ(xml.triangles.size(), builtin.triangles.size());
    EXPECT_EQ(std::memcmp(xml.triangles.data(), builtin.triangles.data(),
                          xml.triangles.size() * sizeof(Triangle)),
              0);
    EXPECT_EQ(xml.camera.vfov_deg, builtin.camera.vfov_deg);
    RenderOptions o;
    o.width = o.height = 32;
    o.spp = 2;
    o.integrator.seed = 4;
    DeviceInfo dev = test::device();
    RenderResult a = render(xml, dev, o), b = render(builtin, dev, o);
    ASSERT_EQ(a.film.pixels.size(), b.film.pixels.size());
    EXPECT_EQ(std::memcmp(a.film.pixels.data(), b.film.pixels.data(),
                          a.film.pixels.size() * sizeof(FilmPixel)),
              0);
    EXPECT_GT(a.film.summary().mean, 0.01);
}
}  // namespace
}  // namespace tide

namespace tide {
namespace {
// A Mitsuba 0.6 scene with camelCase names loads as its Mitsuba 3 upgrade would.
TEST(MitsubaLoader, UpgradesOldCamelCaseScenes) {
    std::string path = write_xml("old.xml", R"(<scene version="0.6.0">
    <integrator type="path"><integer name="maxDepth" value="5"/></integrator>
    <sensor type="perspective">
        <transform name="toWorld"><lookat origin="0 0 -3" target="0 0 0" up="0 1 0"/></transform>
        <sampler type="independent"><integer name="sampleCount" value="12"/></sampler>
    </sensor>
    <shape type="disk">
        <bsdf type="dielectric"><float name="intIOR" value="1.4"/><float name="extIOR" value="1.0"/></bsdf>
    </shape>
</scene>)");
    Scene s = load_scene(path);
    fs::remove(path);
    EXPECT_EQ(s.max_depth, 5u);
    EXPECT_EQ(s.spp, 12u);
    EXPECT_NEAR(s.camera.position.z, -3.0f, 1e-6f);
    ASSERT_EQ(s.triangles.size(), 64u);
    EXPECT_FLOAT_EQ(s.materials[0].ior, 1.4f);
}
}  // namespace
}  // namespace tide

namespace tide {
namespace {
// <rfilter type="gaussian"> is parsed, and renders deterministically (filter importance
// sampling: each sample still belongs to one pixel), differing from the box filter's image.
TEST(MitsubaLoader, GaussianPixelFilter) {
    std::string path = write_xml("filter.xml", R"(<scene version="3.0.0">
    <sensor type="perspective"><film type="hdrfilm"><rfilter type="gaussian">
        <float name="stddev" value="0.75"/></rfilter></film></sensor>
    <shape type="rectangle"/>
</scene>)");
    Scene parsed = load_scene(path);
    fs::remove(path);
    EXPECT_FLOAT_EQ(parsed.camera.filter_stddev, 0.75f);

    Scene box = load_scene("cornell"), gauss = box;
    gauss.camera.filter_stddev = 0.5f;
    RenderOptions o;
    o.width = o.height = 24;
    o.spp = 2;
    DeviceInfo dev = test::device();
    RenderResult g1 = render(gauss, dev, o), g2 = render(gauss, dev, o), b = render(box, dev, o);
    EXPECT_EQ(g1.nan_dropped, 0u);
    EXPECT_EQ(std::memcmp(g1.film.pixels.data(), g2.film.pixels.data(),
                          g1.film.pixels.size() * sizeof(FilmPixel)),
              0);
    EXPECT_NE(std::memcmp(g1.film.pixels.data(), b.film.pixels.data(),
                          g1.film.pixels.size() * sizeof(FilmPixel)),
              0);
    // Same mean radiance within 4 combined standard errors (the filter only moves samples
    // within about two pixels; its bias at the image border is far below this noise).
    RenderOptions more = o;
    more.width = more.height = 32;
    more.spp = 8;
    Film::Summary sg = render(gauss, dev, more).film.summary();
    Film::Summary sb = render(box, dev, more).film.summary();
    EXPECT_NEAR(sg.mean, sb.mean, 4.0 * std::hypot(sg.mean_std_error, sb.mean_std_error));
}
}  // namespace
}  // namespace tide

namespace tide {
namespace {
void expect_vec(glm::vec3 a, glm::vec3 b, const char* what) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-5f) << what << " component " << k;
}
void expect_uv(glm::vec2 a, glm::vec2 b, const char* what) {
    EXPECT_NEAR(a.x, b.x, 1e-6f) << what;
    EXPECT_NEAR(a.y, b.y, 1e-6f) << what;
}
glm::vec3 corner(const Triangle& t, int k) {
    return glm::make_vec3(&t.v0x + 3 * k);
}

// obj and ply shapes: vertex normals through the inverse transpose of to_world (here a
// non-uniform scale, then a rotation), permuted with the corners when the winding is swapped
// (flip_normals, which also negates them, or a mirroring to_world); face_normals drops them;
// flip_tex_coords (obj only, default true) maps v to 1 - v.
TEST(MitsubaLoader, MeshShapesTransformNormalsAndKeepUVs) {
    const std::string tag = std::to_string(::getpid());
    fs::path dir = fs::temp_directory_path();
    std::string obj = "tide_xml_" + tag + "tri.obj", ply = "tide_xml_" + tag + "tri.ply";
    std::ofstream(dir / obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 1 0 1\nvn 0 1 1\n"
                                "vt 0 0\nvt 1 0.25\nvt 0 1\nf 1/1/1 2/2/2 3/3/3\n";
    std::ofstream(dir / ply) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                "property float y\nproperty float z\nproperty float nx\n"
                                "property float ny\nproperty float nz\nproperty float u\n"
                                "property float v\nelement face 1\n"
                                "property list uchar int vertex_indices\nend_header\n"
                                "0 0 0 0 0 1 0 0\n1 0 0 1 0 1 1 0.25\n0 1 0 0 1 1 0 1\n3 0 1 2\n";
    const std::string turn = R"(<transform name="to_world"><scale x="2" y="1" z="1"/>
        <rotate z="1" angle="90"/></transform>)";
    auto shape = [&](const std::string& type, const std::string& file, const std::string& body) {
        return "<shape type=\"" + type + "\"><string name=\"filename\" value=\"" + file + "\"/>" +
               body + "</shape>\n";
    };
    std::string path =
        write_xml("mesh.xml",
                  "<scene version=\"3.0.0\">\n" + shape("obj", obj, turn) +
                      shape("obj", obj, turn + "<boolean name=\"flip_normals\" value=\"true\"/>") +
                      shape("obj", obj, turn + "<boolean name=\"face_normals\" value=\"true\"/>") +
                      shape("obj", obj,
                            "<boolean name=\"flip_tex_coords\" value=\"false\"/><transform "
                            "name=\"to_world\"><scale x=\"-1\"/></transform>") +
                      shape("ply", ply, turn) + "</scene>\n");
    Scene s = load_scene(path);
    fs::remove(path);
    fs::remove(dir / obj);
    fs::remove(dir / ply);
    ASSERT_EQ(s.triangles.size(), 5u);
    ASSERT_EQ(s.shading.size(), 5u);
    const float r = 1.0f / std::sqrt(2.0f), a = 1.0f / std::sqrt(5.0f);
    // Corner normals of the plain transform: (0,0,1); (1,0,1) -> S^-1 (0.5,0,1) -> R (0,0.5,1);
    // (0,1,1) -> R (-1,0,1); normalized.
    const glm::vec3 n0(0, 0, 1), n1(0, a, 2 * a), n2(-r, 0, r);
    {
        const TriangleShading& sh = s.shading[0];
        expect_vec(corner(s.triangles[0], 1), {0, 2, 0}, "scaled, turned vertex 1");
        expect_vec(corner(s.triangles[0], 2), {-1, 0, 0}, "turned vertex 2");
        expect_vec(sh.n[0], n0, "n0");
        expect_vec(sh.n[1], n1, "n1");
        expect_vec(sh.n[2], n2, "n2");
        expect_uv(sh.uv[0], {0, 1}, "uv0 flipped");
        expect_uv(sh.uv[1], {1, 0.75f}, "uv1 flipped");
        expect_uv(sh.uv[2], {0, 0}, "uv2 flipped");
    }
    {  // flip_normals: corners 1 and 2 swap with their attributes; normals negated
        const TriangleShading& sh = s.shading[1];
        expect_vec(corner(s.triangles[1], 1), {-1, 0, 0}, "flipped vertex 1");
        expect_vec(sh.n[0], -n0, "flipped n0");
        expect_vec(sh.n[1], -n2, "flipped n1");
        expect_vec(sh.n[2], -n1, "flipped n2");
        expect_uv(sh.uv[1], {0, 0}, "flipped uv1");
        expect_uv(sh.uv[2], {1, 0.75f}, "flipped uv2");
    }
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s.shading[2].n[k], glm::vec3(0.0f)) << "face_normals";
    {  // mirrored in x: the winding swaps, the normals mirror (not negate), v unflipped
        const TriangleShading& sh = s.shading[3];
        expect_vec(corner(s.triangles[3], 1), {0, 1, 0}, "mirrored vertex 1");
        expect_vec(corner(s.triangles[3], 2), {-1, 0, 0}, "mirrored vertex 2");
        expect_vec(sh.n[0], n0, "mirrored n0");
        expect_vec(sh.n[1], {0, r, r}, "mirrored n1");
        expect_vec(sh.n[2], {-r, 0, r}, "mirrored n2");
        expect_uv(sh.uv[1], {0, 1}, "mirrored uv1");
        expect_uv(sh.uv[2], {1, 0.25f}, "mirrored uv2");
        const Triangle& t = s.triangles[3];
        glm::vec3 g = glm::cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0));
        EXPECT_GT(glm::dot(g, sh.n[0]), 0.0f) << "winding and normals agree";
    }
    {  // ply: as the obj, v as in the file
        const TriangleShading& sh = s.shading[4];
        expect_vec(corner(s.triangles[4], 1), {0, 2, 0}, "ply vertex 1");
        expect_vec(sh.n[1], n1, "ply n1");
        expect_vec(sh.n[2], n2, "ply n2");
        expect_uv(sh.uv[1], {1, 0.25f}, "ply uv1");
    }
}

// Nesting deep enough to overflow the parser's recursion is an error, not a crash.
TEST(MitsubaLoader, DeepNestingIsAnError) {
    std::string deep;
    for (int i = 0; i < 100000; ++i) deep += "<bsdf type=\"twosided\">";
    deep += "<bsdf type=\"diffuse\"/>";
    for (int i = 0; i < 100000; ++i) deep += "</bsdf>";
    std::string e =
        error_of("<scene version=\"3.0.0\">\n<shape type=\"cube\">\n" + deep + "</shape></scene>");
    EXPECT_NE(e.find(":3: <bsdf type=\"twosided\">: elements nested more than 64 deep"),
              std::string::npos)
        << e.substr(0, 200);
}

// The built-in shapes carry Mitsuba's uv: rectangle (x, y) / 2 + 1/2, disk (r, phi / 2 pi),
// cube each face over [0, 1]^2.
TEST(MitsubaLoader, BuiltInShapesHaveMitsubasUVs) {
    std::string path = write_xml("uv.xml", R"(<scene version="3.0.0">
    <shape type="rectangle"/><shape type="disk"/><shape type="cube"/>
</scene>)");
    Scene s = load_scene(path);
    fs::remove(path);
    ASSERT_EQ(s.triangles.size(), 2u + 64u + 12u);
    for (int t = 0; t < 2; ++t)
        for (int k = 0; k < 3; ++k) {
            glm::vec3 p = corner(s.triangles[t], k);
            expect_uv(s.shading[t].uv[k], 0.5f * glm::vec2(p) + 0.5f, "rectangle");
        }
    for (int i = 0; i < 64; ++i) {
        const TriangleShading& sh = s.shading[2 + i];
        EXPECT_EQ(sh.uv[0].x, 0.0f) << "disk centre";
        for (int k = 1; k < 3; ++k) {
            glm::vec3 p = corner(s.triangles[2 + i], k);
            EXPECT_NEAR(sh.uv[k].x, glm::length(p), 1e-6f);
            float phi = std::atan2(p.y, p.x) / (2.0f * 3.14159265f);
            if (phi < 0.0f || (i == 63 && k == 2)) phi += 1.0f;  // the seam closes at v = 1
            EXPECT_NEAR(sh.uv[k].y, phi, 1e-5f) << "disk triangle " << i << " corner " << k;
        }
    }
    // Cube face +z, as Mitsuba's: corners (1,-1,1) (1,1,1) (-1,1,1) with uv (0,1) (1,1) (1,0).
    const Triangle& z = s.triangles[66 + 6];
    expect_vec(corner(z, 0), {1, -1, 1}, "cube +z corner 0");
    expect_vec(corner(z, 2), {-1, 1, 1}, "cube +z corner 2");
    expect_uv(s.shading[66 + 6].uv[0], {0, 1}, "cube +z uv0");
    expect_uv(s.shading[66 + 6].uv[1], {1, 1}, "cube +z uv1");
    expect_uv(s.shading[66 + 6].uv[2], {1, 0}, "cube +z uv2");
    for (int i = 0; i < 12; ++i) {
        const Triangle& t = s.triangles[66 + i];
        glm::vec3 g = glm::cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0));
        glm::vec3 centre = (corner(t, 0) + corner(t, 1) + corner(t, 2)) / 3.0f;
        EXPECT_GT(glm::dot(g, centre), 0.0f) << "cube triangle " << i << " faces outwards";
        for (int k = 0; k < 3; ++k) {
            glm::vec2 uv = s.shading[66 + i].uv[k];
            EXPECT_TRUE((uv.x == 0 || uv.x == 1) && (uv.y == 0 || uv.y == 1)) << i;
        }
    }
}
}  // namespace
}  // namespace tide
