// Mitsuba 3 XML scenes: parsed values (not only that loading succeeds) and errors that name
// the file, the line and the element.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>

#include "error.h"
#include "render/render.h"
#include "scene/cie_data.h"
#include "scene/device_scene.h"
#include "scene/materials.h"
#include "scene/scene.h"
#include "scene/spectrum.h"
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
    e = error_of("<scene version=\"3.0.0\">\n<emitter type=\"sunsky\"/></scene>");
    EXPECT_NE(e.find(":2: <emitter type=\"sunsky\">: unsupported emitter"), std::string::npos) << e;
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
    EXPECT_TRUE(test::bitwise_equal(a.film, b.film));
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
// Mitsuba's defaults where the file says nothing: a Gaussian filter of sigma 0.5 (box only when
// written), unlimited depth with or without an <integrator>, and a 50 mm lens on the 36 x 24 mm
// diagonal (34.02 degrees along x on a square film), also from focal_length and fov_axis.
TEST(MitsubaLoader, MitsubasDefaults) {
    auto load = [](const std::string& integrator, const std::string& sensor,
                   const std::string& film) {
        std::string path = write_xml("defaults.xml", "<scene version=\"3.0.0\">" + integrator +
                                                         "<sensor type=\"perspective\">" + sensor +
                                                         "<film type=\"hdrfilm\"><integer "
                                                         "name=\"width\" value=\"64\"/><integer "
                                                         "name=\"height\" value=\"64\"/>" +
                                                         film +
                                                         "</film></sensor><shape "
                                                         "type=\"rectangle\"/></scene>");
        Scene s = load_scene(path);
        fs::remove(path);
        return s;
    };
    Scene plain = load("", "", "");
    EXPECT_FLOAT_EQ(plain.camera.filter_stddev, 0.5f);
    EXPECT_EQ(plain.max_depth, UINT32_MAX);
    EXPECT_NEAR(plain.camera.vfov_deg, 34.0221, 1e-3);  // square: x and y alike
    EXPECT_EQ(load("<integrator type=\"path\"/>", "", "").max_depth, UINT32_MAX);
    EXPECT_EQ(load("", "", "<rfilter type=\"box\"/>").camera.filter_stddev, 0.0f);
    Scene lens = load("", "<string name=\"focal_length\" value=\"35mm\"/>", "");
    EXPECT_NEAR(lens.camera.vfov_deg,
                2.0 * std::atan(std::hypot(36.0, 24.0) / 70.0 / std::sqrt(2.0)) * 180.0 / M_PI,
                1e-3);
    EXPECT_NEAR(load("",
                     "<float name=\"fov\" value=\"60\"/><string name=\"fov_axis\" "
                     "value=\"diagonal\"/>",
                     "")
                    .camera.vfov_deg,
                2.0 * std::atan(std::tan(M_PI / 6.0) / std::sqrt(2.0)) * 180.0 / M_PI, 1e-3);
    EXPECT_THROW(load("",
                      "<float name=\"fov\" value=\"60\"/><float name=\"focal_length\" "
                      "value=\"50\"/>",
                      ""),
                 Error);
}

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
    box.camera.filter_stddev = 0.0f;
    gauss.camera.filter_stddev = 0.5f;
    RenderOptions o;
    o.width = o.height = 24;
    o.spp = 2;
    DeviceInfo dev = test::device();
    RenderResult g1 = render(gauss, dev, o), g2 = render(gauss, dev, o), b = render(box, dev, o);
    EXPECT_EQ(g1.nan_dropped, 0u);
    EXPECT_TRUE(test::bitwise_equal(g1.film, g2.film));
    EXPECT_FALSE(test::bitwise_equal(g1.film, b.film));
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

// ---------------------------------------------------------------------------------------------
// Includes, values, spectra, sensor clipping and crop, spheres, emitters, textures, validation.
namespace tide {
namespace {
// A directory of its own for scenes that name other files.
// Removed at exit; one per process, since CTest runs each test in its own.
fs::path temp_dir() {
    static struct Dir {
        fs::path path = fs::temp_directory_path() / ("tide_xml_dir_" + std::to_string(::getpid()));
        ~Dir() {
            std::error_code ec;
            fs::remove_all(path, ec);
        }
    } dir;
    fs::create_directories(dir.path);
    return dir.path;
}
std::string write_file(const std::string& name, const std::string& text) {
    fs::path p = temp_dir() / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
}
// The scene `body` (the children of <scene>), written as `name` and loaded.
Scene load_body(const std::string& body, const std::string& name = "scene.xml") {
    return load_scene(write_file(name, "<scene version=\"3.0.0\">\n" + body + "</scene>\n"));
}
// The error loading `body` gives (the scene's file is temp_dir()/err.xml; line 1 is <scene>).
std::string body_error(const std::string& body) {
    try {
        load_body(body, "err.xml");
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}
// What loading `body` prints on stderr.
std::string body_warnings(const std::string& body) {
    testing::internal::CaptureStderr();
    load_body(body, "warn.xml");
    return testing::internal::GetCapturedStderr();
}
const std::string kShape = "<shape type=\"rectangle\"/>\n";
#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

// Mitsuba's file resolver: <path> directories (relative to the file that names them) are
// searched first, the latest first; a directory that does not exist is an error.
TEST(MitsubaResolver, PathElementsAreSearchedFirst) {
    write_file("res/a/mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write_file("res/b/mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
    auto shape = std::string(
        "<shape type=\"obj\"><string name=\"filename\" value=\"mesh.obj\"/>"
        "</shape>\n");
    EXPECT_EQ(load_body("<path value=\"a\"/>\n" + shape, "res/s.xml").triangles.size(), 1u);
    EXPECT_EQ(
        load_body("<path value=\"a\"/><path value=\"b\"/>\n" + shape, "res/s.xml").triangles.size(),
        2u);
    EXPECT_HAS(body_error("<path value=\"nowhere\"/>\n" + kShape),
               "err.xml:2: <path>: no such directory");
    EXPECT_HAS(body_error("<path/>\n" + kShape), "the value attribute is missing");
}

// thindielectric, the orthographic sensor (its to_world's x scale is the half width) and the
// perspective principal point offset.
TEST(MitsubaValues, ThinDielectricAndOrthographic) {
    Scene t = load_body(
        "<shape type=\"rectangle\"><bsdf type=\"thindielectric\"><float "
        "name=\"int_ior\" value=\"1.33\"/></bsdf></shape>\n");
    EXPECT_EQ(t.materials.back().type, TIDE_BRDF_THIN_DIELECTRIC);
    EXPECT_FLOAT_EQ(t.materials.back().ior, 1.33f / 1.000277f);
    Scene o = load_body(
        "<sensor type=\"orthographic\"><transform name=\"to_world\"><scale "
        "x=\"3\" y=\"3\"/></transform></sensor>\n" +
        kShape);
    EXPECT_FLOAT_EQ(o.camera.ortho_half_width, 3.0f);
    Scene p = load_body(
        "<sensor type=\"perspective\"><float name=\"principal_point_offset_x\" "
        "value=\"0.2\"/><float name=\"principal_point_offset_y\" "
        "value=\"-0.1\"/></sensor>\n" +
        kShape);
    EXPECT_FLOAT_EQ(p.camera.ppo_x, 0.2f);
    EXPECT_FLOAT_EQ(p.camera.ppo_y, -0.1f);
    EXPECT_HAS(body_error("<sensor type=\"radiancemeter\"/>\n" + kShape),
               "unsupported sensor 'radiancemeter' (Tide renders: perspective, orthographic, "
               "thinlens)");
    // thinlens: aperture_radius required, focus_distance by default the far clip, no scale.
    Scene tl = load_body(
        "<sensor type=\"thinlens\"><float name=\"aperture_radius\" "
        "value=\"0.2\"/><float name=\"far_clip\" value=\"50\"/></sensor>\n" +
        kShape);
    EXPECT_FLOAT_EQ(tl.camera.lens_radius, 0.2f);
    EXPECT_FLOAT_EQ(tl.camera.focus_distance, 50.0f);
    EXPECT_HAS(body_error("<sensor type=\"thinlens\"/>\n" + kShape),
               "thinlens needs aperture_radius");
    EXPECT_HAS(body_error("<sensor type=\"thinlens\"><float name=\"aperture_radius\" "
                          "value=\"0.2\"/>\n<transform name=\"to_world\"><scale value=\"2\"/>"
                          "</transform></sensor>\n" +
                          kShape),
               "scale factors in a thinlens's to_world are not allowed");
}

// Named indices of refraction are Mitsuba's; another name lists them.
TEST(MitsubaValues, NamedIndicesOfRefraction) {
    Scene s = load_body(
        "<shape type=\"sphere\"><bsdf type=\"dielectric\"><string name=\"int_ior\" "
        "value=\"diamond\"/><string name=\"ext_ior\" value=\"water\"/></bsdf>"
        "</shape>\n");
    EXPECT_FLOAT_EQ(s.materials.back().ior, 2.419f / 1.333f);
    Scene p = load_body("<shape type=\"sphere\"><bsdf type=\"plastic\"/></shape>\n");
    EXPECT_FLOAT_EQ(p.materials.back().ior, 1.49f / 1.000277f);  // polypropylene in air
    std::string e = body_error(
        "<shape type=\"sphere\"><bsdf type=\"dielectric\"><string "
        "name=\"int_ior\" value=\"glass\"/></bsdf></shape>\n");
    EXPECT_HAS(e, "unknown index of refraction 'glass' (a number, or one of: vacuum, helium");
    EXPECT_HAS(e, "bk7, sodium chloride, amber, pet, diamond)");
}

// Sides (docs/numerics.md): Mitsuba's opaque BSDFs and a shape's default are one-sided, twosided
// makes them two-sided, and wraps opaque BSDFs only; Tide's own models stay two-sided.
TEST(MitsubaValues, OneSidedUnlessTwosided) {
    auto flags = [](const std::string& shape_body) {
        return load_body("<shape type=\"sphere\">" + shape_body + "</shape>\n")
            .materials.back()
            .flags;
    };
    for (const char* t : {"diffuse", "conductor", "roughconductor", "plastic", "roughplastic"}) {
        std::string b = std::string("<bsdf type=\"") + t + "\"/>";
        EXPECT_NE(flags(b) & TIDE_BRDF_F_ONE_SIDED, 0u) << t;
        EXPECT_EQ(flags("<bsdf type=\"twosided\">" + b + "</bsdf>") & TIDE_BRDF_F_ONE_SIDED, 0u)
            << t;
    }
    EXPECT_NE(flags("") & TIDE_BRDF_F_ONE_SIDED, 0u);  // Mitsuba's default diffuse
    EXPECT_EQ(flags("<bsdf type=\"phong\"/>") & TIDE_BRDF_F_ONE_SIDED, 0u);
    EXPECT_EQ(flags("<bsdf type=\"dielectric\"/>") & TIDE_BRDF_F_ONE_SIDED, 0u);
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"twosided\">\n<bsdf "
                          "type=\"dielectric\"/></bsdf></shape>"),
               "err.xml:3: <bsdf type=\"dielectric\">: twosided wraps opaque BSDFs only");
    Scene s = load_body("<shape type=\"sphere\"><bsdf type=\"diffuse\"/></shape>\n");
    EXPECT_TRUE(prepare_scene(s).features.one_sided);
}

// twosided with two BSDFs (docs/numerics.md, "Sides"): the back's material right after the
// front's, both two-sided, the primitives flagged; a pair inside another BSDF, a third bsdf
// and a transmissive side are errors.
TEST(MitsubaLoader, TwosidedWithTwoBsdfsGivesTheBackTheNextMaterial) {
    Scene s = load_body(
        "<shape type=\"rectangle\"><bsdf type=\"twosided\"><bsdf type=\"diffuse\"/>"
        "<bsdf type=\"roughconductor\"/></bsdf></shape>\n");
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[0].type, static_cast<uint32_t>(TIDE_BRDF_LAMBERT));
    EXPECT_EQ(s.materials[0].back, 1);
    EXPECT_EQ(s.materials[1].type, static_cast<uint32_t>(TIDE_BRDF_ROUGH_CONDUCTOR));
    EXPECT_EQ(s.materials[1].back, -1);
    for (const SceneMaterial& m : s.materials) EXPECT_EQ(m.flags & TIDE_BRDF_F_ONE_SIDED, 0u);
    DeviceScene d = prepare_scene(s);
    EXPECT_TRUE(d.features.two_bsdfs);
    EXPECT_EQ(d.brdf_types.size(), 2u);  // the back's shade kernel is built too
    for (uint32_t info : d.prim_info) EXPECT_EQ(info, 0u | TIDE_PRIM_BACK);
    EXPECT_FALSE(prepare_scene(load_body("<shape type=\"cube\"/>\n")).features.two_bsdfs);
    const std::string pair =
        "<bsdf type=\"twosided\"><bsdf type=\"diffuse\"/><bsdf type=\"diffuse\"/></bsdf>";
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"mask\">\n" + pair + "</bsdf></shape>"),
               "err.xml:3: <bsdf type=\"twosided\">: twosided with two BSDFs is supported on a "
               "shape, not nested in another bsdf");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"twosided\"><bsdf type=\"diffuse\"/>"
                          "<bsdf type=\"diffuse\"/>\n<bsdf type=\"diffuse\"/></bsdf></shape>"),
               "err.xml:3: <bsdf type=\"diffuse\">: twosided takes two bsdfs at most");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"twosided\"><bsdf type=\"diffuse\"/>"
                          "\n<bsdf type=\"dielectric\"/></bsdf></shape>"),
               "err.xml:3: <bsdf type=\"dielectric\">: twosided wraps opaque BSDFs only");
}

// null and mask (docs/brdfs.md, "Null and mask"): the opacity (Mitsuba's default 0.5, an rgb's
// channel mean, a texture as a grey copy: a checkerboard's means, exchanged), the nested
// material as it is, the features; nested masks and a twosided around one are errors.
TEST(MitsubaValues, NullAndMask) {
    auto mat = [](const std::string& bsdf) {
        return load_body("<shape type=\"sphere\">" + bsdf + "</shape>\n").materials.back();
    };
    SceneMaterial n = mat("<bsdf type=\"null\"/>");
    EXPECT_EQ(n.opacity, 0.0f);
    EXPECT_EQ(n.flags & TIDE_BRDF_F_ONE_SIDED, 0u);
    SceneMaterial m = mat("<bsdf type=\"mask\"><bsdf type=\"conductor\"/></bsdf>");
    EXPECT_EQ(m.opacity, 0.5f);
    EXPECT_EQ(m.type, TIDE_BRDF_MIRROR);
    EXPECT_NE(m.flags & TIDE_BRDF_F_ONE_SIDED, 0u);  // the bare conductor's, from behind
    EXPECT_FLOAT_EQ(mat("<bsdf type=\"mask\"><rgb name=\"opacity\" value=\"0.1, 0.2, 0.6\"/>"
                        "<bsdf type=\"diffuse\"/></bsdf>")
                        .opacity,
                    0.3f);
    Scene s = load_body(
        "<shape type=\"sphere\"><bsdf type=\"mask\"><texture type=\"checkerboard\" "
        "name=\"opacity\"><rgb name=\"color0\" value=\"1, 0, 0\"/></texture><bsdf "
        "type=\"diffuse\"/></bsdf></shape>\n");
    const SceneMaterial& t = s.materials.back();
    ASSERT_GE(t.opacity_tex, 0);
    EXPECT_FLOAT_EQ(s.textures[t.opacity_tex].color1.g, 1.0f / 3.0f);  // exchanged
    EXPECT_FLOAT_EQ(s.textures[t.opacity_tex].color0.r, 0.2f);
    EXPECT_TRUE(prepare_scene(s).features.mask);
    EXPECT_TRUE(prepare_scene(s).features.mask_seen);  // no environment
    Scene plain = load_body("<shape type=\"sphere\"><bsdf type=\"diffuse\"/></shape>\n");
    EXPECT_FALSE(prepare_scene(plain).features.mask);
    Scene sky = load_body(
        "<emitter type=\"constant\"/><shape type=\"sphere\"><bsdf type=\"null\"/></shape>\n");
    EXPECT_TRUE(prepare_scene(sky).features.mask);
    EXPECT_FALSE(prepare_scene(sky).features.mask_seen);
    Scene direct = load_body(
        "<integrator type=\"direct\"/><shape type=\"sphere\"><bsdf type=\"null\"/></shape>\n");
    EXPECT_FALSE(prepare_scene(direct).features.mask_seen);  // every sample counts
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"mask\">\n<bsdf "
                          "type=\"null\"/></bsdf></shape>"),
               "err.xml:3: <bsdf type=\"null\">: a null or mask inside a mask is not supported");
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"twosided\">\n<bsdf "
                          "type=\"mask\"><bsdf type=\"diffuse\"/></bsdf></bsdf></shape>"),
               "err.xml:3: <bsdf type=\"mask\">: twosided around a null or mask");
    EXPECT_HAS(body_error("<shape type=\"sphere\">\n<bsdf type=\"mask\"/></shape>"),
               "err.xml:3: <bsdf type=\"mask\">: mask needs a nested <bsdf>");
    EXPECT_HAS(
        body_error("<shape type=\"sphere\"><bsdf type=\"mask\">\n<float "
                   "name=\"opacity\" value=\"1.5\"/><bsdf type=\"diffuse\"/></bsdf></shape>"),
        "err.xml:3: <float>");
}

// blendbsdf (docs/brdfs.md, "blendbsdf"): the blend and its components as materials (each after
// its blend, a shape's emission on every one), the weight (a float, an rgb's mean, a texture's
// grey copy), twosided and mask around a blend reaching its components, the nesting depth and
// the BRDF types of the features; what is not supported is an error at the element.
TEST(MitsubaValues, BlendBsdf) {
    const std::string rc = "<bsdf type=\"roughconductor\"/>", dif = "<bsdf type=\"diffuse\"/>";
    auto blend = [](const std::string& weight, const std::string& a, const std::string& b) {
        return "<bsdf type=\"blendbsdf\">" + weight + a + b + "</bsdf>";
    };
    const std::string w3 = "<float name=\"weight\" value=\"0.3\"/>";
    Scene s = load_body("<shape type=\"sphere\">" + blend(w3, dif, rc) +
                        "<emitter type=\"area\"><rgb name=\"radiance\" value=\"2\"/></emitter>"
                        "</shape>\n");
    ASSERT_EQ(s.materials.size(), 3u);
    const SceneMaterial& b = s.materials[0];
    EXPECT_FLOAT_EQ(b.blend_weight, 0.3f);
    EXPECT_EQ(b.blend_index[0], 1);
    EXPECT_EQ(b.blend_index[1], 2);
    EXPECT_TRUE(b.blend.empty());
    EXPECT_EQ(s.materials[1].type, static_cast<uint32_t>(TIDE_BRDF_LAMBERT));
    EXPECT_EQ(s.materials[2].type, static_cast<uint32_t>(TIDE_BRDF_ROUGH_CONDUCTOR));
    for (const SceneMaterial& m : s.materials) EXPECT_EQ(m.emission, glm::vec3(2.0f));
    for (int i : {1, 2}) EXPECT_NE(s.materials[i].flags & TIDE_BRDF_F_ONE_SIDED, 0u);
    DeviceScene d = prepare_scene(s);
    EXPECT_EQ(d.features.blend, 1u);
    EXPECT_EQ(d.brdf_types, (std::vector<uint32_t>{TIDE_BRDF_LAMBERT, TIDE_BRDF_ROUGH_CONDUCTOR}));
    EXPECT_HAS(d.build_options(), "-DTIDE_BLEND=1u");
    EXPECT_EQ(prepare_scene(load_body(kShape)).features.blend, 0u);
    EXPECT_EQ(prepare_scene(load_body(kShape)).build_options().find("TIDE_BLEND"),
              std::string::npos);

    // Nested, around twosided and inside twosided and mask: the components carry the sides
    // and the opacity; an rgb weight is its mean; the depth is 2.
    Scene n = load_body(
        "<shape type=\"sphere\"><bsdf type=\"mask\"><float name=\"opacity\" value=\"0.7\"/>"
        "<bsdf type=\"twosided\">" +
        blend("<rgb name=\"weight\" value=\"0.1, 0.2, 0.6\"/>", blend(w3, dif, rc),
              "<bsdf type=\"roughplastic\"/>") +
        "</bsdf></bsdf></shape>\n");
    ASSERT_EQ(n.materials.size(), 5u);
    EXPECT_FLOAT_EQ(n.materials[0].blend_weight, 0.3f);
    EXPECT_EQ(n.materials[0].blend_index[0], 1);  // the inner blend, then the plastic
    EXPECT_EQ(n.materials[1].blend_index[0], 3);
    for (int i : {2, 3, 4}) {
        EXPECT_EQ(n.materials[i].flags & TIDE_BRDF_F_ONE_SIDED, 0u) << i;
        EXPECT_FLOAT_EQ(n.materials[i].opacity, 0.7f) << i;
    }
    DeviceScene dn = prepare_scene(n);
    EXPECT_EQ(dn.features.blend, 2u);
    EXPECT_TRUE(dn.features.mask);
    Scene t = load_body(
        "<shape type=\"sphere\"><bsdf type=\"blendbsdf\"><texture "
        "type=\"checkerboard\" name=\"weight\"><rgb name=\"color0\" value=\"1, 0, "
        "0\"/></texture><bsdf type=\"twosided\">" +
        dif + "</bsdf>" + rc + "</bsdf></shape>\n");
    const SceneMaterial& tb = t.materials[0];
    ASSERT_GE(tb.blend_tex, 0);
    EXPECT_FLOAT_EQ(t.textures[tb.blend_tex].color1.g, 1.0f / 3.0f);  // exchanged, as a mask's
    EXPECT_EQ(t.materials[1].flags & TIDE_BRDF_F_ONE_SIDED, 0u);      // the twosided diffuse
    EXPECT_NE(t.materials[2].flags & TIDE_BRDF_F_ONE_SIDED, 0u);      // the bare conductor
    EXPECT_TRUE(prepare_scene(t).features.textures);

    // A twosided pair of blends: the back right after the front, the components after both.
    Scene p = load_body("<shape type=\"rectangle\"><bsdf type=\"twosided\">" + blend(w3, dif, rc) +
                        blend(w3, rc, dif) + "</bsdf></shape>\n");
    ASSERT_EQ(p.materials.size(), 6u);
    EXPECT_EQ(p.materials[0].back, 1);
    EXPECT_EQ(p.materials[1].blend_index[0], 4);

    EXPECT_HAS(body_error("<shape type=\"sphere\">\n" + blend("", dif, rc) + "</shape>"),
               "err.xml:3: <bsdf type=\"blendbsdf\">: blendbsdf needs a weight");
    EXPECT_HAS(body_error("<shape type=\"sphere\">\n" + blend(w3, dif, "") + "</shape>"),
               "err.xml:3: <bsdf type=\"blendbsdf\">: blendbsdf needs two nested bsdfs");
    EXPECT_HAS(body_error("<shape type=\"sphere\">" + blend(w3, dif + rc, "\n" + dif) + "</shape>"),
               "err.xml:3: <bsdf type=\"diffuse\">: blendbsdf takes two nested bsdfs, not more");
    EXPECT_HAS(body_error("<shape type=\"sphere\">" +
                          blend("\n<float name=\"weight\" value=\"1.5\"/>", dif, rc) + "</shape>"),
               "err.xml:3: <float>");
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"normalmap\">\n" +
                          blend(w3, dif, rc) + "</bsdf></shape>"),
               "err.xml:3: <bsdf type=\"blendbsdf\">: normalmap around a blendbsdf is not "
               "supported");
    EXPECT_HAS(body_error("<shape type=\"sphere\">" +
                          blend(w3, "\n<bsdf type=\"twosided\">" + dif + rc + "</bsdf>", dif) +
                          "</shape>"),
               "err.xml:3: <bsdf type=\"twosided\">: twosided with two BSDFs is supported on a "
               "shape, not nested in another bsdf");
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"twosided\">\n" +
                          blend(w3, "<bsdf type=\"conductor\"/>", "<bsdf type=\"dielectric\"/>") +
                          "</bsdf></shape>"),
               "err.xml:3: <bsdf type=\"blendbsdf\">: twosided wraps opaque BSDFs only");
    // Mitsuba weights a delta sample by the other component's density: not supported.
    const std::string mixes = "blendbsdf of a bsdf with a delta lobe";
    EXPECT_HAS(body_error("<shape type=\"sphere\">\n" +
                          blend(w3, dif, "<bsdf type=\"dielectric\"/>") + "</shape>"),
               "err.xml:3: <bsdf type=\"blendbsdf\">: " + mixes);
    const std::string pc = blend(w3, "<bsdf type=\"plastic\"/>", "<bsdf type=\"conductor\"/>");
    EXPECT_HAS(body_error("<shape type=\"sphere\">" + pc + "</shape>"), mixes);
    EXPECT_HAS(body_error("<shape type=\"sphere\">" +
                          blend(w3, "<bsdf type=\"mask\">" + dif + "</bsdf>",
                                "<bsdf type=\"roughdielectric\"/>") +
                          "</shape>"),
               mixes);
    for (const std::string& ok :
         {blend(w3, "<bsdf type=\"dielectric\"/>", "<bsdf type=\"conductor\"/>"),
          blend(w3, "<bsdf type=\"mask\">" + dif + "</bsdf>", rc),
          blend(w3, "<bsdf type=\"null\"/>", "<bsdf type=\"conductor\"/>")})
        EXPECT_EQ(body_error("<shape type=\"sphere\">" + ok + "</shape>"), "(no error)") << ok;
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"mask\">" +
                          blend(w3, dif, "\n<bsdf type=\"null\"/>") + "</bsdf></shape>"),
               "a null or mask inside a mask is not supported");
}

// Conductors as Mitsuba reads them: the exact Fresnel term of a named material or of eta and k;
// "none" (the default of both) reflects everything; hide_emitters reaches the scene.
TEST(MitsubaValues, ConductorsAndHideEmitters) {
    auto bsdf = [](const std::string& b) {
        return load_body("<shape type=\"sphere\">" + b + "</shape>\n").materials.back();
    };
    SceneMaterial cu =
        bsdf("<bsdf type=\"conductor\"><string name=\"material\" value=\"Cu\"/></bsdf>");
    EXPECT_EQ(cu.type, TIDE_BRDF_MIRROR);
    EXPECT_EQ(cu.flags, TIDE_BRDF_F_CONDUCTOR | TIDE_BRDF_F_ONE_SIDED);
    EXPECT_FLOAT_EQ(cu.k.x, metal("copper").k.x);
    SceneMaterial ek = bsdf(
        "<bsdf type=\"conductor\"><rgb name=\"eta\" value=\"1, 2, 3\"/>"
        "<float name=\"k\" value=\"4\"/></bsdf>");
    EXPECT_EQ(ek.eta, glm::vec3(1, 2, 3));
    EXPECT_EQ(ek.k, glm::vec3(4));
    SceneMaterial none = bsdf("<bsdf type=\"conductor\"/>");
    EXPECT_EQ(none.flags, TIDE_BRDF_F_ONE_SIDED);  // a plain mirror, black from behind
    EXPECT_EQ(none.specular, glm::vec3(1.0f));
    SceneMaterial rough = bsdf("<bsdf type=\"roughconductor\"/>");
    EXPECT_EQ(rough.eta, glm::vec3(0.0f));
    EXPECT_EQ(rough.k, glm::vec3(1.0f));
    EXPECT_HAS(
        body_error("<shape type=\"sphere\"><bsdf type=\"conductor\"><string name=\"material\" "
                   "value=\"Cu\"/><float name=\"k\" value=\"4\"/></bsdf></shape>\n"),
        "give material or eta and k, not both");
    EXPECT_TRUE(load_body("<integrator type=\"path\"><boolean name=\"hide_emitters\" "
                          "value=\"true\"/></integrator>\n" +
                          kShape)
                    .hide_emitters);
    EXPECT_HAS(body_error("<integrator type=\"volpath\"/>\n" + kShape),
               "unsupported integrator 'volpath' (Tide renders: path, direct, moment, aov)");
}

// Mitsuba's direct integrator is the path integrator's first two vertices; a zero sample
// count would drop a technique (delta lights, or emitters seen in mirrors), which Tide refuses.
TEST(MitsubaValues, DirectIntegratorAndRoughPlastic) {
    Scene d = load_body(
        "<integrator type=\"direct\"><integer name=\"emitter_samples\" "
        "value=\"4\"/><boolean name=\"hide_emitters\" value=\"true\"/>"
        "</integrator>\n" +
        kShape);
    EXPECT_EQ(d.max_depth, 2u);
    EXPECT_TRUE(d.hide_emitters);
    EXPECT_HAS(body_error("<integrator type=\"direct\">\n<integer name=\"bsdf_samples\" "
                          "value=\"0\"/></integrator>\n" +
                          kShape),
               "emitter_samples and bsdf_samples of 0 are not supported");
    EXPECT_HAS(body_error("<integrator type=\"direct\"><integer name=\"max_depth\" "
                          "value=\"3\"/></integrator>\n" +
                          kShape),
               "unsupported property 'max_depth'");
    // roughplastic: Beckmann by default (Mitsuba's), GGX on request, isotropic only.
    auto bsdf = [](const std::string& b) {
        return load_body("<shape type=\"sphere\">" + b + "</shape>\n").materials.back();
    };
    SceneMaterial beck = bsdf("<bsdf type=\"roughplastic\"/>");
    EXPECT_EQ(beck.type, TIDE_BRDF_ROUGH_PLASTIC);
    EXPECT_EQ(beck.flags & TIDE_BRDF_F_BECKMANN, TIDE_BRDF_F_BECKMANN);
    EXPECT_FLOAT_EQ(beck.alpha_x, 0.1f);
    SceneMaterial ggx = bsdf(
        "<bsdf type=\"roughplastic\"><string name=\"distribution\" "
        "value=\"ggx\"/><float name=\"alpha\" value=\"0.3\"/></bsdf>");
    EXPECT_EQ(ggx.flags & TIDE_BRDF_F_BECKMANN, 0u);
    EXPECT_FLOAT_EQ(ggx.alpha_y, 0.3f);
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"roughplastic\"><float "
                          "name=\"alpha_u\" value=\"0.3\"/></bsdf></shape>\n"),
               "roughplastic is isotropic (as in Mitsuba): give alpha");
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"roughplastic\"><string "
                          "name=\"distribution\" value=\"phong\"/></bsdf></shape>\n"),
               "distribution must be beckmann or ggx");
}

// moment: the nested integrator renders (its depth read), and its name, or Mitsuba's name for
// an unnamed argument, names the layers; one nested integrator, not a moment.
TEST(MitsubaValues, MomentIntegrator) {
    Scene named = load_body(
        "<integrator type=\"moment\"><integrator type=\"path\" name=\"pt\"><integer "
        "name=\"max_depth\" value=\"3\"/></integrator></integrator>\n" +
        kShape);
    EXPECT_EQ(named.moment, "pt");
    EXPECT_EQ(named.max_depth, 3u);
    Scene direct = load_body(
        "<integrator type=\"moment\"><integrator type=\"direct\"/></integrator>\n" + kShape);
    EXPECT_EQ(direct.moment, "_arg_0");
    EXPECT_EQ(direct.max_depth, 2u);
    EXPECT_EQ(load_body(kShape).moment, "");
    EXPECT_HAS(body_error("<integrator type=\"moment\"/>\n" + kShape),
               "moment needs a nested <integrator>");
    EXPECT_HAS(body_error("<integrator type=\"moment\"><integrator type=\"path\"/>\n"
                          "<integrator type=\"direct\"/></integrator>\n" +
                          kShape),
               ":3: <integrator type=\"direct\">: moment with a second nested integrator");
    EXPECT_HAS(body_error("<integrator type=\"moment\"><integrator type=\"moment\"><integrator "
                          "type=\"path\"/></integrator></integrator>\n" +
                          kShape),
               "a moment inside a moment");
}

// aov: the aovs string's layers in order, the nested integrator (its name, or Mitsuba's for an
// unnamed one) and its depth; without one a black image (emitters only, hidden). Shapes are
// numbered 1, 2, ... in the file's order, triangles within their mesh (the tessellated disk is
// one primitive, as Mitsuba's analytic one). Unknown and unsupported types, a second nested
// integrator and nesting with moment are errors naming the element.
TEST(MitsubaValues, AovIntegrator) {
    Scene s = load_body(
        "<integrator type=\"aov\"><string name=\"aovs\" value=\"dd:depth, nn:sh_normal\"/>"
        "<integrator type=\"path\" name=\"img\"><integer name=\"max_depth\" value=\"3\"/>"
        "</integrator></integrator>\n<shape type=\"sphere\"/>\n<shape type=\"disk\"/>\n" +
        kShape + "<emitter type=\"constant\"/>\n");
    ASSERT_EQ(s.aov.layers.size(), 2u);
    EXPECT_EQ(s.aov.layers[1].name, "nn");
    EXPECT_EQ(s.aov.layers[1].type, "sh_normal");
    EXPECT_EQ(s.aov.spec(), "dd:depth,nn:sh_normal");
    EXPECT_TRUE(s.aov.nested);
    EXPECT_EQ(s.aov.nested_name, "img");
    EXPECT_TRUE(s.aov.alpha_one);  // a path integrator seeing an environment
    EXPECT_EQ(s.max_depth, 3u);
    EXPECT_EQ(s.spheres[0].shape_index, 1u);
    ASSERT_EQ(s.shape_of.size(), 64u + 2u);
    EXPECT_EQ(s.shape_of[0], 2u);
    EXPECT_EQ(s.prim_of[63], 0u);  // the disk
    EXPECT_EQ(s.shape_of[64], 3u);
    EXPECT_EQ(s.prim_of[65], 1u);  // the rectangle's second triangle
    Scene black = load_body(
        "<integrator type=\"aov\"><string name=\"aovs\" value=\"a:albedo\"/></integrator>\n" +
        kShape);
    EXPECT_FALSE(black.aov.nested);
    EXPECT_EQ(black.max_depth, 1u);
    EXPECT_TRUE(black.hide_emitters);
    Scene direct = load_body(
        "<integrator type=\"aov\"><string name=\"aovs\" value=\"a:albedo\"/><integrator "
        "type=\"direct\"/></integrator>\n<emitter type=\"constant\"/>\n" +
        kShape);
    EXPECT_EQ(direct.aov.nested_name, "_arg_0");
    EXPECT_FALSE(direct.aov.alpha_one);  // Mitsuba's direct integrator: alpha where it hits
    EXPECT_FALSE(load_body(kShape).aov.present());
    auto aovs = [](const std::string& value) {
        return body_error("<integrator type=\"aov\">\n<string name=\"aovs\" value=\"" + value +
                          "\"/></integrator>\n" + kShape);
    };
    EXPECT_HAS(aovs("dd:depth,x:normal"),
               "err.xml:3: <string>: aovs: unknown AOV type 'normal' (Tide writes: "
               "albedo, depth, position, uv, geo_normal, sh_normal, dp_du, dp_dv, duv_dx, duv_dy, "
               "shape_index, prim_index)");
    EXPECT_HAS(aovs("d:boundary_test"),
               "err.xml:3: <string>: aovs: the AOV type 'boundary_test' is "
               "not supported");
    // dp_du, dp_dv, duv_dx and duv_dy pack the requested real types into the AOV sums' 15 real
    // channels.
    EXPECT_EQ(load_body("<integrator type=\"aov\"><string name=\"aovs\" value=\"a:albedo,"
                        "p:position,g:geo_normal,s:sh_normal,u:dp_du\"/></integrator>\n" +
                        kShape)
                  .aov.layers.size(),
              5u);
    EXPECT_HAS(aovs("a:albedo,p:position,g:geo_normal,s:sh_normal,d:depth,u:dp_du"),
               "with dp_du, dp_dv, duv_dx or duv_dy the real-valued types may take at most 15 "
               "channels (these take 16;");
    EXPECT_HAS(aovs("a:albedo,p:position,g:geo_normal,s:sh_normal,d:depth,t:uv,x:duv_dx"),
               "(these take 17;");
    EXPECT_HAS(body_error("<integrator type=\"aov\"><string name=\"aovs\" value=\"u:dp_dv\"/>"
                          "</integrator>\n<shape type=\"disk\"/>"),
               ":3: <shape type=\"disk\">: the aov type dp_dv on a disk is not supported");
    EXPECT_HAS(body_error("<integrator type=\"aov\"><string name=\"aovs\" value=\"x:duv_dy\"/>"
                          "</integrator>\n<sensor type=\"orthographic\"/>\n" +
                          kShape),
               ":2: <integrator type=\"aov\">: the aov type duv_dy is supported with the "
               "perspective sensor only");
    EXPECT_HAS(aovs("depth"), "'depth' is not a NAME:TYPE pair");
    EXPECT_HAS(body_warnings("<integrator type=\"aov\"/>\n" + kShape),
               "no AOVs and no nested integrator: a black image");
    EXPECT_HAS(body_error("<integrator type=\"aov\"><string name=\"aovs\" value=\"d:depth\"/>"
                          "<integrator type=\"path\"/>\n<integrator type=\"direct\"/>"
                          "</integrator>\n" +
                          kShape),
               ":3: <integrator type=\"direct\">: aov with a second nested integrator");
    EXPECT_HAS(body_error("<integrator type=\"aov\">\n<integrator type=\"moment\"><integrator "
                          "type=\"path\"/></integrator></integrator>\n" +
                          kShape),
               ":3: <integrator type=\"moment\">: a moment inside an aov is not supported");
    EXPECT_HAS(body_error("<integrator type=\"moment\">\n<integrator type=\"aov\"><string "
                          "name=\"aovs\" value=\"d:depth\"/></integrator></integrator>\n" +
                          kShape),
               ":3: <integrator type=\"aov\">: an aov inside a moment is not supported");
}

// roughdielectric: Mitsuba's defaults (bk7 in air, Beckmann, alpha 0.1, reflectance and
// transmittance 1), GGX and anisotropic alpha_u/alpha_v, sample_visible accepted, the
// transmittance in kd and the reflectance in ks (either may be a texture), and the errors:
// equal indices (as Mitsuba), a reflectance or transmittance above 1 (Tide's rule).
TEST(MitsubaValues, RoughDielectric) {
    auto bsdf = [](const std::string& b) {
        return load_body("<shape type=\"sphere\">" + b + "</shape>\n").materials.back();
    };
    SceneMaterial d = bsdf("<bsdf type=\"roughdielectric\"/>");
    EXPECT_EQ(d.type, TIDE_BRDF_ROUGH_DIELECTRIC);
    EXPECT_EQ(d.flags & TIDE_BRDF_F_BECKMANN, TIDE_BRDF_F_BECKMANN);
    EXPECT_FLOAT_EQ(d.ior, 1.5046f / 1.000277f);
    EXPECT_FLOAT_EQ(d.alpha_x, 0.1f);
    EXPECT_FLOAT_EQ(d.alpha_y, 0.1f);
    EXPECT_EQ(d.specular, glm::vec3(1.0f));
    EXPECT_EQ(d.albedo, glm::vec3(1.0f));
    SceneMaterial g = bsdf(
        "<bsdf type=\"roughdielectric\"><string name=\"distribution\" value=\"ggx\"/>"
        "<float name=\"alpha_u\" value=\"0.05\"/><float name=\"alpha_v\" value=\"0.3\"/>"
        "<string name=\"int_ior\" value=\"water\"/><float name=\"ext_ior\" value=\"1\"/>"
        "<boolean name=\"sample_visible\" value=\"false\"/>"
        "<rgb name=\"specular_reflectance\" value=\"0.9, 0.8, 0.7\"/>"
        "<rgb name=\"specular_transmittance\" value=\"0.2, 0.4, 0.6\"/></bsdf>");
    EXPECT_EQ(g.flags & TIDE_BRDF_F_BECKMANN, 0u);
    EXPECT_FLOAT_EQ(g.alpha_x, 0.05f);
    EXPECT_FLOAT_EQ(g.alpha_y, 0.3f);
    EXPECT_FLOAT_EQ(g.ior, 1.333f);
    EXPECT_FLOAT_EQ(g.specular.g, 0.8f);
    EXPECT_FLOAT_EQ(g.albedo.b, 0.6f);
    SceneMaterial t = bsdf(
        "<bsdf type=\"roughdielectric\"><texture type=\"checkerboard\" "
        "name=\"specular_transmittance\"/></bsdf>");
    EXPECT_GE(t.albedo_tex, 0);
    EXPECT_LT(t.specular_tex, 0);
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"roughdielectric\"><float "
                          "name=\"int_ior\" value=\"1.2\"/><float name=\"ext_ior\" "
                          "value=\"1.2\"/></bsdf></shape>\n"),
               "indices of refraction must be positive and differ");
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"roughdielectric\"><rgb "
                          "name=\"specular_reflectance\" value=\"1.2\"/></bsdf></shape>\n"),
               "specular_reflectance must lie in [0, 1]");
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"roughdielectric\"><rgb "
                          "name=\"specular_transmittance\" value=\"1.2\"/></bsdf></shape>\n"),
               "specular_transmittance must lie in [0, 1]");
    EXPECT_HAS(body_error("<shape type=\"sphere\"><bsdf type=\"roughdielectric\"><float "
                          "name=\"alpha\" value=\"0\"/></bsdf></shape>\n"),
               "alpha must be positive");
}

TEST(MitsubaInclude, InsertsTheIncludedScenesChildren) {
    // main.xml includes parts/a.xml (relative to main.xml), which includes b.xml relative to
    // itself (parts/b.xml): a bsdf with an id and a shape, used back in main.xml.
    write_file("parts/b.xml",
               "<scene version=\"3.0.0\">\n<bsdf type=\"diffuse\" id=\"grey\">"
               "<rgb name=\"reflectance\" value=\"0.25\"/></bsdf>\n</scene>\n");
    write_file("parts/a.xml",
               "<scene version=\"3.0.0\">\n<include filename=\"b.xml\"/>\n"
               "<shape type=\"cube\"><ref id=\"grey\"/></shape>\n</scene>\n");
    Scene s = load_body(
        "<include filename=\"parts/a.xml\"/>\n<shape type=\"rectangle\"><ref id=\"grey\"/>"
        "</shape>\n",
        "main.xml");
    ASSERT_EQ(s.triangles.size(), 12u + 2u);  // the cube first: document order
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_FLOAT_EQ(s.materials[0].albedo.g, 0.25f);
    EXPECT_FLOAT_EQ(s.materials[1].albedo.g, 0.25f);
    // A name not found next to the including file is looked up next to the scene file, where
    // Mitsuba's resolver looks: parts/c.xml names "parts/one_cube.xml" as Mitsuba scenes do.
    write_file("parts/one_cube.xml", "<scene version=\"3.0.0\"><shape type=\"cube\"/></scene>");
    write_file("parts/c.xml",
               "<scene version=\"3.0.0\"><include filename=\"parts/one_cube.xml\"/></scene>");
    EXPECT_EQ(load_body("<include filename=\"parts/c.xml\"/>\n").triangles.size(), 12u);
    // An included file that is a single element rather than a <scene>.
    write_file("one_shape.xml", "<shape type=\"cube\"/>\n");
    EXPECT_EQ(load_body("<include filename=\"one_shape.xml\"/>\n").triangles.size(), 12u);
}

TEST(MitsubaInclude, ErrorsNameTheIncludedFileAndDetectCycles) {
    std::string inc = write_file(
        "bad_inc.xml", "<scene version=\"3.0.0\">\n\n<shape type=\"teapot\"/>\n</scene>\n");
    std::string e = body_error("<include filename=\"bad_inc.xml\"/>\n");
    EXPECT_HAS(e, inc + ":3: <shape type=\"teapot\">: unsupported shape");
    write_file("broken_inc.xml", "<scene version=\"3.0.0\">\n<shape type=\"cube\">\n");
    e = body_error("<include filename=\"broken_inc.xml\"/>\n");
    EXPECT_HAS(e, "broken_inc.xml:");
    EXPECT_HAS(e, "XML error");
    e = body_error(kShape + "<include filename=\"nope.xml\"/>\n");
    EXPECT_HAS(e, "err.xml:3: <include>: included file nope.xml not found");
    e = body_error("<include/>\n");
    EXPECT_HAS(e, "err.xml:2: <include>: the filename attribute is missing");
    write_file("cycle_a.xml",
               "<scene version=\"3.0.0\">\n<include filename=\"cycle_b.xml\"/>\n</scene>");
    std::string b =
        write_file("cycle_b.xml",
                   "<scene version=\"3.0.0\">\n\n<include filename=\"cycle_a.xml\"/>\n</scene>");
    e = body_error(kShape + "<include filename=\"cycle_a.xml\"/>\n");
    EXPECT_HAS(e, b + ":3: <include>: include cycle: ");
    EXPECT_HAS(e, "cycle_a.xml -> ");
    e = body_error(kShape + "<include filename=\"err.xml\"/>\n");  // itself
    EXPECT_HAS(e, "err.xml:3: <include>: include cycle");
}

TEST(MitsubaValues, PointAndVector) {
    Scene s = load_body(
        "<shape type=\"sphere\"><point name=\"center\" x=\"1\" z=\"3\"/></shape>\n"
        "<shape type=\"sphere\"><point name=\"center\" value=\"-1, 2.5, 4\"/></shape>\n"
        "<emitter type=\"point\"><vector name=\"position\" y=\"7\"/></emitter>\n");
    ASSERT_EQ(s.spheres.size(), 2u);
    EXPECT_EQ(s.spheres[0].center, glm::vec3(1, 0, 3));  // missing coordinates are 0
    EXPECT_EQ(s.spheres[1].center, glm::vec3(-1, 2.5f, 4));
    ASSERT_EQ(s.point_lights.size(), 1u);
    EXPECT_EQ(s.point_lights[0].position, glm::vec3(0, 7, 0));
    std::string e = body_error(kShape +
                               "<emitter type=\"point\"><point name=\"position\" value=\"1, 2\"/>"
                               "</emitter>\n");
    EXPECT_HAS(e, "err.xml:3: <point>: value: 3 numbers expected");
    e = body_error(
        "<shape type=\"sphere\">\n<point name=\"center\" value=\"1,2,3\" x=\"1\"/>"
        "</shape>\n");
    EXPECT_HAS(e, "err.xml:3: <point>: give either value or x, y, z");
    e = body_error("<shape type=\"sphere\">\n<float name=\"center\" value=\"1\"/></shape>\n");
    EXPECT_HAS(e, "err.xml:3: <float>: center must be a point or vector");
}

// Reference values for spectra: the same integral by fine trapezoids (0.05 nm) over the CIE
// tables, interpolated linearly, with Mitsuba's constants. Mitsuba's 1000-point sum agrees to
// about 0.1 %.
glm::dvec3 reference_rgb(const std::vector<std::pair<double, double>>& pairs, bool reflectance) {
    glm::dvec3 xyz(0.0);
    for (double l = 360.0; l < 830.0; l += 0.05) {
        double lm = l + 0.025, v = 0.0;
        for (size_t i = 0; i + 1 < pairs.size(); ++i)
            if (lm >= pairs[i].first && lm <= pairs[i + 1].first) {
                double w = (lm - pairs[i].first) / (pairs[i + 1].first - pairs[i].first);
                v = (1 - w) * pairs[i].second + w * pairs[i + 1].second;
            }
        double t = (lm - 360.0) / 5.0;
        int i = std::min(static_cast<int>(t), 93);
        double w = t - i;
        auto at = [&](double CieRow::*f) {
            return (1 - w) * kCieTable[i].*f + w * kCieTable[i + 1].*f;
        };
        double k = v * 0.05 / 106.7502593994140625 *
                   (reflectance ? at(&CieRow::d65) / 98.99741751876255 : 1.0);
        xyz += k * glm::dvec3(at(&CieRow::x), at(&CieRow::y), at(&CieRow::z));
    }
    return xyz_to_linear_srgb(xyz);
}

TEST(MitsubaSpectrum, WavelengthValuePairsConvertAsMitsubaRgb) {
    Scene s = load_body(
        "<shape type=\"cube\"><bsdf type=\"diffuse\"><spectrum name=\"reflectance\" "
        "value=\"360:1, 830:1\"/></bsdf></shape>\n"
        "<shape type=\"cube\"><bsdf type=\"diffuse\"><spectrum name=\"reflectance\" "
        "value=\"400:0.1, 500:0.5, 600:0.8\"/></bsdf></shape>\n"
        "<shape type=\"cube\"><emitter type=\"area\"><spectrum name=\"radiance\" "
        "value=\"360:1 830:1\"/></emitter></shape>\n"
        "<shape type=\"cube\"><emitter type=\"area\"><spectrum name=\"radiance\" "
        "value=\"2\"/></emitter></shape>\n"
        "<shape type=\"cube\"><bsdf type=\"diffuse\"><spectrum name=\"reflectance\" "
        "value=\"0.3\"/></bsdf></shape>\n"
        "<shape type=\"cube\"><bsdf type=\"diffuse\"><spectrum name=\"reflectance\" "
        "value=\"360:0.1, 500:0.5, 830:0.9\"/></bsdf></shape>\n");
    ASSERT_EQ(s.materials.size(), 6u);
    // A flat reflectance 1 is white (D65-weighted), within Mitsuba's quadrature error.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.materials[0].albedo[c], 1.0f, 2e-3f) << c;
    // Zero outside 400 .. 600 nm, as in Mitsuba (its 1000-point sum sees the cut at 600 nm to
    // within a step), so this one is mostly green.
    glm::dvec3 ref = reference_rgb({{400, 0.1}, {500, 0.5}, {600, 0.8}}, true);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.materials[1].albedo[c], ref[c], 5e-3) << c;
    EXPECT_GT(s.materials[1].albedo.g, s.materials[1].albedo.r);
    ref = reference_rgb({{360, 0.1}, {500, 0.5}, {830, 0.9}}, true);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.materials[5].albedo[c], ref[c], 2e-3) << c;
    EXPECT_GT(s.materials[5].albedo.r, s.materials[5].albedo.g);  // rising towards red
    EXPECT_GT(s.materials[5].albedo.g, s.materials[5].albedo.b);
    // A flat emission spectrum is Mitsuba's equal-energy light: xyz_to_srgb(1, 1, 1), pinkish.
    glm::dvec3 e = reference_rgb({{360, 1}, {830, 1}}, false);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.materials[2].emission[c], e[c], 2e-3) << c;
    EXPECT_NEAR(s.materials[2].emission.r, 1.2048f, 3e-3f);
    EXPECT_NEAR(s.materials[2].emission.b, 0.9089f, 3e-3f);
    EXPECT_FLOAT_EQ(s.materials[3].emission.r, 2.0f * 1.204794f);  // a constant, the same way
    EXPECT_FLOAT_EQ(s.materials[3].emission.g, 2.0f * 0.948291f);
    EXPECT_FLOAT_EQ(s.materials[3].emission.b, 2.0f * 0.908916f);
    EXPECT_EQ(s.materials[4].albedo, glm::vec3(0.3f));  // a constant reflectance is grey
}

// Spectrum files: the values Mitsuba 3.9.1's scalar_rgb gives for the same files (read back
// with mi.traverse), as a reflectance, a conductor's eta and a point light's intensity.
TEST(MitsubaSpectrum, SpectrumFilesConvertAsMitsuba) {
    write_file("r.spd", "# a reflectance\n360 0.1\n450 0.3\n  550   0.8 \n650 0.5\n830 0.2\n");
    write_file("e.spd", "360 0.2\n500 1.5\n830 2.5\n");
    Scene s = load_body(
        "<shape type=\"sphere\"><bsdf type=\"diffuse\"><spectrum name=\"reflectance\" "
        "filename=\"r.spd\"/></bsdf></shape>\n"
        "<shape type=\"sphere\"><bsdf type=\"conductor\"><spectrum name=\"eta\" "
        "filename=\"e.spd\"/></bsdf></shape>\n"
        "<emitter type=\"point\"><spectrum name=\"intensity\" "
        "filename=\"e.spd\"/></emitter>\n");
    const glm::vec3 albedo(0.604917f, 0.732413f, 0.291454f), eta(1.91141f, 1.65295f, 0.994143f),
        intensity(2.28107f, 1.57292f, 0.882203f);
    // eta and k (not emitted) convert as a reflectance does, D65-weighted, without its bound;
    // a constant is flat.
    Scene k = load_body(
        "<shape type=\"sphere\"><bsdf type=\"conductor\"><spectrum name=\"eta\" value=\"1.5\"/>"
        "<spectrum name=\"k\" value=\"400:2.0, 600:3.0\"/></bsdf></shape>\n");
    const glm::vec3 k_ref(0.568636f, 2.8346f, 2.23199f);
    for (int c = 0; c < 3; ++c) {
        EXPECT_FLOAT_EQ(k.materials[0].eta[c], 1.5f);
        EXPECT_NEAR(k.materials[0].k[c], k_ref[c], 3e-3f) << c;
        EXPECT_NEAR(s.materials[0].albedo[c], albedo[c], 2e-3f) << c;
        EXPECT_NEAR(s.materials[1].eta[c], eta[c], 3e-3f) << c;
        EXPECT_NEAR(s.point_lights[0].intensity[c], intensity[c], 3e-3f) << c;
    }
}

TEST(MitsubaSpectrum, BadSpectraAreErrors) {
    auto refl = [](const std::string& v) {
        return body_error(
            "<shape type=\"cube\"><bsdf type=\"diffuse\">\n<spectrum "
            "name=\"reflectance\" value=\"" +
            v + "\"/></bsdf></shape>\n");
    };
    EXPECT_HAS(refl("500:0.5, 400:0.5"), "err.xml:3: <spectrum>: wavelengths must ascend");
    EXPECT_HAS(refl("400:0.5, 400:0.6"), "wavelengths must ascend");
    EXPECT_HAS(refl("400:nan, 500:0.5"), "'nan' is not a finite number");
    EXPECT_HAS(refl("400:inf, 500:0.5"), "'inf' is not a finite number");
    EXPECT_HAS(refl("400:-0.1, 500:0.5"), "is not a finite number >= 0");
    EXPECT_HAS(refl("400:1.5, 500:0.5"), "reflectance 1.5 at 400 nm is above 1");
    EXPECT_HAS(refl("500:0.5"), "at least two wavelength:value pairs");
    EXPECT_HAS(refl("900:0.5, 1000:0.5"), "misses the 360 to 830 nm");
    EXPECT_HAS(refl("400-0.5, 500:0.5"), "'400-0.5' is not a wavelength:value pair");
    EXPECT_HAS(refl("-5:0.5, 500:0.5"), "wavelength -5 is not a positive number");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"diffuse\">\n<spectrum "
                          "name=\"reflectance\" filename=\"none.spd\"/></bsdf></shape>\n"),
               "err.xml:3: <spectrum>: spectrum file none.spd not found (looked in");
    EXPECT_HAS(body_error("<shape type=\"cube\"><emitter type=\"area\">\n<spectrum "
                          "type=\"blackbody\" name=\"radiance\"><float name=\"temperature\" "
                          "value=\"3000\"/></spectrum></emitter></shape>\n"),
               "err.xml:3: <spectrum type=\"blackbody\">: a blackbody spectrum: Mitsuba renders "
               "it in its spectral");
    write_file("bad.spd", "# wavelength value\n400 0.5\n500 0.5 0.6\n");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"diffuse\">\n<spectrum "
                          "name=\"reflectance\" filename=\"bad.spd\"/></bsdf></shape>\n"),
               "bad.spd:3: expected a wavelength and a value, got '500 0.5 0.6'");
    // A saturated green reflectance lies outside sRGB: clamped to [0, 1] with a warning.
    testing::internal::CaptureStderr();
    Scene s = load_body(
        "<shape type=\"cube\"><bsdf type=\"diffuse\">\n<spectrum "
        "name=\"reflectance\" value=\"500:0, 520:1, 540:0\"/></bsdf></shape>\n",
        "warn.xml");
    std::string w = testing::internal::GetCapturedStderr();
    EXPECT_HAS(w, "warn.xml:3: <spectrum>: the spectrum's colour is outside the sRGB gamut");
    EXPECT_EQ(s.materials[0].albedo.r, 0.0f);
    EXPECT_GT(s.materials[0].albedo.g, 0.0f);
}
}  // namespace
}  // namespace tide

namespace tide {
namespace {
const char* kSensorHead = "<sensor type=\"perspective\">\n";

TEST(MitsubaSensor, ClipDistancesAndCropWindow) {
    Scene s = load_body(std::string(kSensorHead) +
                        "<float name=\"near_clip\" value=\"0.5\"/><float name=\"far_clip\" "
                        "value=\"250\"/>\n<film type=\"hdrfilm\"><integer name=\"width\" "
                        "value=\"40\"/><integer name=\"height\" value=\"30\"/>\n"
                        "<integer name=\"crop_offset_x\" value=\"3\"/><integer "
                        "name=\"crop_offset_y\" value=\"4\"/><integer name=\"crop_width\" "
                        "value=\"10\"/><integer name=\"crop_height\" value=\"20\"/></film>\n"
                        "</sensor>\n" +
                        kShape);
    EXPECT_EQ(s.camera.near_clip, 0.5f);
    EXPECT_EQ(s.camera.far_clip, 250.0f);
    EXPECT_EQ(s.width, 40);
    EXPECT_EQ(s.height, 30);
    EXPECT_EQ(s.camera.crop_x, 3);
    EXPECT_EQ(s.camera.crop_y, 4);
    EXPECT_EQ(s.camera.crop_width, 10);
    EXPECT_EQ(s.camera.crop_height, 20);
    Scene d = load_body(std::string(kSensorHead) + "</sensor>\n" + kShape);
    EXPECT_EQ(d.camera.near_clip, 1e-2f);  // Mitsuba's defaults
    EXPECT_EQ(d.camera.far_clip, 1e4f);
    EXPECT_EQ(d.camera.crop_width, 0);  // no crop
    EXPECT_EQ(d.width, 768);            // Mitsuba's film when none is given
    EXPECT_EQ(d.height, 576);

    auto sensor_error = [](const std::string& inner) {
        return body_error(std::string(kSensorHead) + inner + "</sensor>\n" + kShape);
    };
    EXPECT_HAS(sensor_error("<float name=\"near_clip\" value=\"0\"/>\n"),
               "err.xml:2: <sensor type=\"perspective\">: near_clip must be positive and smaller "
               "than far_clip");
    EXPECT_HAS(sensor_error("<float name=\"near_clip\" value=\"5\"/><float name=\"far_clip\" "
                            "value=\"5\"/>"),
               "near_clip must be positive and smaller than far_clip");
    EXPECT_HAS(sensor_error("<float name=\"far_clip\" value=\"inf\"/>"),
               "err.xml:3: <float>: 'inf' is not a finite number");
    std::string film =
        "<film type=\"hdrfilm\"><integer name=\"width\" value=\"40\"/><integer "
        "name=\"height\" value=\"30\"/>\n";
    EXPECT_HAS(sensor_error(film + "<integer name=\"crop_offset_x\" value=\"35\"/><integer "
                                   "name=\"crop_width\" value=\"6\"/></film>"),
               "err.xml:3: <film type=\"hdrfilm\">: the crop window 6 x 30 at (35, 0) does not "
               "lie inside the 40 x 30 film");
    EXPECT_HAS(sensor_error(film + "<integer name=\"crop_offset_y\" value=\"1\"/></film>"),
               "the crop window 40 x 30 at (0, 1) does not lie inside");  // Mitsuba's defaults
    EXPECT_HAS(sensor_error(film + "<integer name=\"crop_height\" value=\"0\"/></film>"),
               "does not lie inside");
    EXPECT_HAS(sensor_error(film + "<integer name=\"crop_offset_x\" value=\"-1\"/><integer "
                                   "name=\"crop_width\" value=\"2\"/></film>"),
               "at (-1, 0) does not lie inside");
}

// The crop window of a scene file renders bitwise the matching window of the full film.
TEST(MitsubaSensor, CropRendersAWindowOfTheFullFilm) {
    auto scene = [](const std::string& crop) {
        return load_body(
            std::string(kSensorHead) +
                "<transform name=\"to_world\"><lookat origin=\"0, 0, -4\" target=\"0, 0, 0\" "
                "up=\"0, 1, 0\"/></transform>\n<film type=\"hdrfilm\"><integer name=\"width\" "
                "value=\"20\"/><integer name=\"height\" value=\"16\"/>" +
                crop +
                "</film>\n</sensor>\n"
                "<shape type=\"cube\"><transform name=\"to_world\"><rotate y=\"1\" "
                "angle=\"30\"/></transform></shape>\n"
                "<shape type=\"rectangle\"><transform name=\"to_world\"><scale value=\"3\"/>"
                "<translate z=\"2\"/></transform><boolean name=\"flip_normals\" value=\"true\"/>"
                "<emitter type=\"area\"><rgb name=\"radiance\" value=\"3\"/></emitter></shape>\n",
            crop.empty() ? "full.xml" : "crop.xml");
    };
    Scene full = scene(""), crop = scene(
                                "<integer name=\"crop_offset_x\" value=\"6\"/><integer "
                                "name=\"crop_offset_y\" value=\"5\"/><integer name=\"crop_width\" "
                                "value=\"9\"/><integer name=\"crop_height\" value=\"4\"/>");
    RenderOptions o;
    o.spp = 4;
    o.integrator.seed = 2;
    DeviceInfo dev = test::device();
    Film f = render(full, dev, o).film, c = render(crop, dev, o).film;
    ASSERT_EQ(f.width, 20);
    ASSERT_EQ(c.width, 9);
    ASSERT_EQ(c.height, 4);
    for (int y = 0; y < 4; ++y)
        EXPECT_EQ(std::memcmp(&c.pixels[y * 9], &f.pixels[(y + 5) * 20 + 6], 9 * sizeof(FilmPixel)),
                  0)
            << "row " << y;
    EXPECT_GT(f.summary().mean, 0.01);
}

TEST(MitsubaShapes, Spheres) {
    Scene s = load_body(
        "<bsdf type=\"diffuse\" id=\"red\"><rgb name=\"reflectance\" value=\"0.8, 0.1, "
        "0.1\"/></bsdf>\n"
        "<shape type=\"sphere\"><point name=\"center\" x=\"1\" y=\"2\" z=\"3\"/><float "
        "name=\"radius\" value=\"0.5\"/><ref id=\"red\"/></shape>\n"
        "<shape type=\"sphere\"><transform name=\"to_world\"><scale value=\"2\"/><rotate "
        "x=\"1\" angle=\"40\"/><translate x=\"-3\"/></transform><float name=\"radius\" "
        "value=\"1.5\"/><point name=\"center\" value=\"0, 1, 0\"/>"
        "<boolean name=\"flip_normals\" value=\"true\"/>"
        "<emitter type=\"area\"><rgb name=\"radiance\" value=\"4, 5, 6\"/></emitter></shape>\n"
        "<shape type=\"sphere\"><bsdf type=\"conductor\"/></shape>\n");
    ASSERT_EQ(s.spheres.size(), 3u);
    EXPECT_TRUE(s.triangles.empty());  // a sphere-only scene is a scene
    EXPECT_EQ(s.spheres[0].center, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.spheres[0].radius, 0.5f);
    EXPECT_FALSE(s.spheres[0].flip_normals);
    EXPECT_EQ(s.materials[s.spheres[0].material].albedo, glm::vec3(0.8f, 0.1f, 0.1f));
    // center (0, 1, 0) scaled by 2, turned 40 degrees about x, moved by -3 in x.
    const SceneSphere& b = s.spheres[1];
    float a = glm::radians(40.0f);
    EXPECT_NEAR(b.center.x, -3.0f, 1e-5f);
    EXPECT_NEAR(b.center.y, 2.0f * std::cos(a), 1e-5f);
    EXPECT_NEAR(b.center.z, 2.0f * std::sin(a), 1e-5f);
    EXPECT_NEAR(b.radius, 3.0f, 1e-5f);
    EXPECT_TRUE(b.flip_normals);
    // Its texture frame turned with it: the quaternion of 40 degrees about x.
    EXPECT_NEAR(b.rotation.w, std::cos(a / 2), 1e-5f);
    EXPECT_NEAR(b.rotation.x, std::sin(a / 2), 1e-5f);
    EXPECT_EQ(s.spheres[0].rotation, glm::quat(1, 0, 0, 0));
    EXPECT_EQ(s.materials[b.material].emission, glm::vec3(4, 5, 6));
    EXPECT_EQ(s.materials[b.material].type, TIDE_BRDF_LAMBERT);  // the default bsdf
    EXPECT_EQ(s.spheres[2].center, glm::vec3(0.0f));             // the defaults
    EXPECT_EQ(s.spheres[2].radius, 1.0f);
    EXPECT_EQ(s.materials[s.spheres[2].material].type, TIDE_BRDF_MIRROR);

    auto sphere_error = [](const std::string& inner) {
        return body_error("<shape type=\"sphere\">\n" + inner + "</shape>\n");
    };
    EXPECT_HAS(sphere_error("<transform name=\"to_world\">\n<scale x=\"1\" y=\"2\"/></transform>"),
               "err.xml:3: <transform>: a sphere's to_world may translate, rotate and scale "
               "uniformly; non-uniform scale and shear are not allowed");
    EXPECT_HAS(sphere_error("<transform name=\"to_world\"><matrix value=\"1 0.5 0 0 0 1 0 0 0 0 1 "
                            "0 0 0 0 1\"/></transform>"),
               "non-uniform scale and shear are not allowed");
    EXPECT_HAS(sphere_error("<transform name=\"to_world\"><scale x=\"-1\"/></transform>"),
               "err.xml:3: <transform>: a sphere's to_world must not mirror");
    EXPECT_HAS(sphere_error("<float name=\"radius\" value=\"0\"/>"),
               "err.xml:3: <float>: radius must be positive");
    EXPECT_HAS(sphere_error("<float name=\"radius\" value=\"-2\"/>"), "radius must be positive");
    EXPECT_HAS(sphere_error("<transform name=\"to_world\"><scale value=\"0\"/></transform>"),
               "err.xml:3: <scale>: a scale of 0 collapses the shape");
    EXPECT_HAS(sphere_error("<bsdf type=\"diffuse\"/><bsdf type=\"diffuse\"/>"),
               "err.xml:3: <bsdf type=\"diffuse\">: a second bsdf for one shape");
    EXPECT_HAS(sphere_error("<float name=\"radius\" value=\"1\"/><float name=\"radius\" "
                            "value=\"2\"/>"),
               "err.xml:3: <shape type=\"sphere\">: property 'radius' is given twice");
}

// shapegroup and instance: a group is not rendered by itself; each instance places a copy of
// its shapes by the instance's to_world after their own, sharing the group's materials; the
// errors Mitsuba gives (no emitters, no nesting, a ref to a group) name file and line.
TEST(MitsubaShapes, InstancesPlaceTheirGroupStoredOnce) {
    const std::string group =
        "<shape type=\"shapegroup\" id=\"g\">\n"
        "<shape type=\"rectangle\"><transform name=\"to_world\"><translate x=\"1\"/></transform>"
        "</shape>\n"
        "<shape type=\"sphere\"><float name=\"radius\" value=\"0.5\"/>"
        "<bsdf type=\"conductor\"/></shape>\n</shape>\n";
    auto instance = [](const std::string& transform) {
        return "<shape type=\"instance\"><ref id=\"g\"/><transform name=\"to_world\">" + transform +
               "</transform></shape>\n";
    };
    Scene s = load_body(group + instance("<scale value=\"2\"/>") +
                        instance("<rotate z=\"1\" angle=\"90\"/><translate y=\"5\"/>"));
    // The group's primitives once, in its own space, and two instances of it.
    ASSERT_EQ(s.triangles.size(), 2u);
    ASSERT_EQ(s.spheres.size(), 1u);
    ASSERT_EQ(s.groups.size(), 1u);
    EXPECT_EQ(s.groups[0].tri_begin, 0u);
    EXPECT_EQ(s.groups[0].tri_end, 2u);
    EXPECT_EQ(s.groups[0].sphere_end, 1u);
    ASSERT_EQ(s.instances.size(), 2u);
    EXPECT_EQ(s.instances[1].group, 0u);
    EXPECT_EQ(s.materials.size(), 2u);  // the group's two, shared by both instances
    // The rectangle's corner (-1, -1, 0), moved to (0, -1, 0) in the group ...
    const glm::vec4 corner(s.triangles[0].v0x, s.triangles[0].v0y, s.triangles[0].v0z, 1.0f);
    EXPECT_EQ(glm::vec3(corner), glm::vec3(0, -1, 0));
    // ... then scaled by 2, or turned to (1, 0, 0) and moved up.
    EXPECT_EQ(glm::vec3(s.instances[0].to_world * corner), glm::vec3(0, -2, 0));
    glm::vec3 turned = glm::vec3(s.instances[1].to_world * corner);
    EXPECT_NEAR(turned.x, 1.0f, 1e-6f);
    EXPECT_NEAR(turned.y, 5.0f, 1e-6f);
    EXPECT_FLOAT_EQ(s.spheres[0].radius, 0.5f);
    EXPECT_HAS(body_error(group + instance("<matrix value=\"1 0 0 0 0 1 0 0 0 1 0 0 0 0 0 1\"/>")),
               "err.xml:6: <transform>: an instance's to_world must be invertible");
    EXPECT_EQ(load_body(group + kShape).triangles.size(), 2u);  // a group alone adds nothing
    EXPECT_HAS(body_error("<shape type=\"shapegroup\"><shape type=\"sphere\"/></shape>\n" + kShape),
               "err.xml:2: <shape type=\"shapegroup\">: a shapegroup needs an id");
    EXPECT_HAS(body_error("<shape type=\"shapegroup\" id=\"g\">\n<shape type=\"sphere\"><emitter "
                          "type=\"area\"/></shape></shape>\n" +
                          kShape),
               "err.xml:3: <emitter type=\"area\">: an emitter in a shapegroup");
    EXPECT_HAS(body_error(group + "<shape type=\"shapegroup\" id=\"h\">\n" + instance("") +
                          "</shape>\n" + kShape),
               "nested instancing is not supported");
    EXPECT_HAS(body_error("<shape type=\"instance\"/>\n" + kShape),
               "err.xml:2: <shape type=\"instance\">: an instance needs a <ref");
    EXPECT_HAS(body_error(instance("") + group),
               "err.xml:2: <ref>: no shapegroup with id 'g' before it");
    EXPECT_HAS(body_error(group + "<shape type=\"instance\"><ref id=\"g\"/><float name=\"radius\" "
                                  "value=\"1\"/></shape>\n"),
               "unsupported property 'radius'");
}
}  // namespace
}  // namespace tide

namespace tide {
namespace {
// Writes an image file through OpenImageIO: width x height x channels values of `type`.
template <typename T>
std::string write_image_file(const std::string& name, int w, int h, int channels,
                             OIIO::TypeDesc type, const std::vector<T>& data) {
    std::string path = (temp_dir() / name).string();
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(w, h, channels, type);
    EXPECT_TRUE(out->open(path, spec) && out->write_image(type, data.data()) && out->close())
        << out->geterror();
    return path;
}
float srgb_to_linear(float v) {  // IEC 61966-2-1
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

TEST(MitsubaEmitters, PointSpotDirectionalConstantAndEnvmap) {
    // A 4 x 2 float map: texel i has value i / 10 in red, 0.5 in green, 1 in blue.
    std::vector<float> map;
    for (int i = 0; i < 8; ++i) map.insert(map.end(), {i / 10.0f, 0.5f, 1.0f});
    write_image_file("sky.exr", 4, 2, 3, OIIO::TypeDesc::FLOAT, map);
    Scene s = load_body(kShape +
                        "<emitter type=\"point\"><point name=\"position\" value=\"1, 2, 3\"/>"
                        "<rgb name=\"intensity\" value=\"10, 20, 30\"/></emitter>\n"
                        "<emitter type=\"point\"><transform name=\"to_world\"><translate x=\"4\" "
                        "y=\"5\" z=\"6\"/></transform></emitter>\n"
                        "<emitter type=\"envmap\"><string name=\"filename\" value=\"sky.exr\"/>"
                        "<float name=\"scale\" value=\"2.5\"/><transform name=\"to_world\">"
                        "<rotate y=\"1\" angle=\"90\"/><scale value=\"3\"/><translate x=\"7\"/>"
                        "</transform></emitter>\n");
    ASSERT_EQ(s.point_lights.size(), 2u);
    EXPECT_EQ(s.point_lights[0].position, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.point_lights[0].intensity, glm::vec3(10, 20, 30));
    EXPECT_EQ(s.point_lights[1].position, glm::vec3(4, 5, 6));
    EXPECT_EQ(s.point_lights[1].intensity, glm::vec3(1.0f));  // Mitsuba's default
    ASSERT_TRUE(s.environment.present);
    ASSERT_EQ(s.environment.texture, 0);
    ASSERT_EQ(s.textures.size(), 1u);
    const SceneTexture& t = s.textures[0];
    EXPECT_EQ(t.kind, SceneTexture::Bitmap);
    EXPECT_EQ(t.width, 4);
    EXPECT_EQ(t.height, 2);
    ASSERT_EQ(t.rgb.size(), 24u);
    EXPECT_FLOAT_EQ(t.rgb[3 * 5], 0.5f);  // float images are linear: read as written
    EXPECT_FLOAT_EQ(t.rgb[3 * 5 + 2], 1.0f);
    EXPECT_FLOAT_EQ(s.environment.scale, 2.5f);
    // Only the rotation of to_world is kept: 90 degrees about y takes x to -z.
    glm::vec4 x = s.environment.to_world * glm::vec4(1, 0, 0, 0);
    EXPECT_NEAR(x.z, -1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(glm::vec3(x)), 1.0f, 1e-6f);
    EXPECT_EQ(glm::vec3(s.environment.to_world[3]), glm::vec3(0.0f));

    Scene c = load_body(kShape +
                        "<emitter type=\"constant\"><rgb name=\"radiance\" value=\"0.5, "
                        "1, 2\"/></emitter>\n");
    EXPECT_TRUE(c.environment.present);
    EXPECT_EQ(c.environment.texture, -1);
    EXPECT_EQ(c.environment.radiance, glm::vec3(0.5f, 1, 2));
    EXPECT_EQ(load_body(kShape + "<emitter type=\"constant\"/>").environment.radiance,
              glm::vec3(1.0f));

    // Spot: at to_world's origin along its +z, Mitsuba's defaults (cutoff 20, beam 3/4 of it).
    Scene sp = load_body(kShape +
                         "<emitter type=\"spot\"><transform name=\"to_world\"><lookat "
                         "origin=\"1, 2, 3\" target=\"1, 0, 3\" up=\"0, 0, 1\"/>"
                         "</transform><rgb name=\"intensity\" value=\"5\"/></emitter>\n"
                         "<emitter type=\"spot\"><float name=\"cutoff_angle\" value=\"40\"/>"
                         "<float name=\"beam_width\" value=\"10\"/></emitter>\n");
    ASSERT_EQ(sp.point_lights.size(), 2u);
    const PointLight& a = sp.point_lights[0];
    EXPECT_TRUE(a.spot);
    EXPECT_EQ(a.position, glm::vec3(1, 2, 3));
    EXPECT_NEAR(a.axis.y, -1.0f, 1e-6f);
    EXPECT_EQ(a.intensity, glm::vec3(5.0f));
    EXPECT_FLOAT_EQ(a.cutoff_degrees, 20.0f);
    EXPECT_FLOAT_EQ(a.beam_degrees, 15.0f);
    EXPECT_EQ(sp.point_lights[1].axis, glm::vec3(0, 0, 1));
    EXPECT_FLOAT_EQ(sp.point_lights[1].beam_degrees, 10.0f);
    // Directional: `direction` or to_world's +z; irradiance 1 by default.
    Scene dl = load_body(kShape +
                         "<emitter type=\"directional\"><vector name=\"direction\" "
                         "value=\"0, -2, 0\"/><rgb name=\"irradiance\" value=\"3\"/>"
                         "</emitter>\n<emitter type=\"directional\"/>\n");
    ASSERT_EQ(dl.directional_lights.size(), 2u);
    EXPECT_EQ(dl.directional_lights[0].direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(dl.directional_lights[0].irradiance, glm::vec3(3.0f));
    EXPECT_EQ(dl.directional_lights[1].direction, glm::vec3(0, 0, 1));
    EXPECT_EQ(dl.directional_lights[1].irradiance, glm::vec3(1.0f));
}

// projector: Mitsuba's defaults (irradiance 1, a 50 mm lens, aspect 1), the pinhole frame of
// to_world (its uniform scale scales the light), the field of view on the image's aspect ratio,
// and the errors.
TEST(MitsubaEmitters, Projector) {
    std::vector<float> img(6 * 4 * 3, 0.5f);
    write_image_file("slide.exr", 6, 4, 3, OIIO::TypeDesc::FLOAT, img);
    Scene s = load_body(kShape +
                        "<emitter type=\"projector\"/>\n"
                        "<emitter type=\"projector\"><texture type=\"bitmap\" name=\"irradiance\">"
                        "<string name=\"filename\" value=\"slide.exr\"/></texture>"
                        "<float name=\"fov\" value=\"60\"/><float name=\"scale\" value=\"3\"/>"
                        "<transform name=\"to_world\"><scale value=\"2\"/><rotate y=\"1\" "
                        "angle=\"90\"/><translate x=\"1\"/></transform></emitter>\n");
    ASSERT_EQ(s.projectors.size(), 2u);
    const ProjectorLight& d = s.projectors[0];
    EXPECT_EQ(d.texture, -1);
    EXPECT_EQ(d.irradiance, glm::vec3(1.0f));
    // 50 mm on the 36 x 24 mm diagonal, square: tan(half the fov) = 43.27 / 100 / sqrt 2 each way.
    EXPECT_NEAR(d.tan_x, std::hypot(36.0, 24.0) / 100.0 / std::sqrt(2.0), 1e-5);
    EXPECT_FLOAT_EQ(d.tan_x, d.tan_y);
    const ProjectorLight& t = s.projectors[1];
    ASSERT_GE(t.texture, 0);
    EXPECT_EQ(s.textures[t.texture].width, 6);
    EXPECT_NEAR(t.tan_x, std::tan(glm::radians(30.0)), 1e-5);  // fov along x (the default)
    EXPECT_NEAR(t.tan_y, t.tan_x / 1.5f, 1e-6);                // the image's aspect, 6 / 4
    EXPECT_NEAR(t.scale, 6.0f, 1e-5f);                         // 3 x to_world's scale 2
    EXPECT_NEAR(t.position.x, 1.0f, 1e-6f);
    EXPECT_NEAR(t.frame[2].x, 1.0f, 1e-6f);  // +z turned 90 degrees about y: +x
    auto error = [](const std::string& inner) {
        return body_error(kShape + "<emitter type=\"projector\">\n" + inner + "</emitter>\n");
    };
    EXPECT_HAS(error("<transform name=\"to_world\"><scale x=\"2\"/></transform>"),
               "err.xml:4: <transform>: a projector's to_world may rotate, translate and scale "
               "uniformly");
    EXPECT_HAS(error("<float name=\"scale\" value=\"-1\"/>"), "scale must be >= 0");
    EXPECT_HAS(error("<float name=\"fov\" value=\"190\"/>"), "fov must be in (0, 180)");
}

// Textured emitters (docs/numerics.md, "Textured emitters"): an area emitter's radiance as a
// texture (nested or by reference) and a spot's projected texture, their light rows, and the
// errors.
TEST(MitsubaEmitters, TexturedAreaEmittersAndSpots) {
    std::vector<float> img = {0.5f, 1.0f, 2.0f, 4.0f, 0.0f, 1.0f};
    write_image_file("glow.exr", 2, 1, 3, OIIO::TypeDesc::FLOAT, img);
    Scene s = load_body(
        "<texture type=\"bitmap\" id=\"glow\"><string name=\"filename\" value=\"glow.exr\"/>"
        "</texture>\n"
        "<shape type=\"rectangle\"><emitter type=\"area\"><texture type=\"checkerboard\" "
        "name=\"radiance\"><rgb name=\"color0\" value=\"0.8\"/><rgb name=\"color1\" "
        "value=\"0.2\"/></texture></emitter></shape>\n"
        "<shape type=\"sphere\"><emitter type=\"area\"><ref name=\"radiance\" id=\"glow\"/>"
        "</emitter></shape>\n"
        "<emitter type=\"spot\"><float name=\"cutoff_angle\" value=\"30\"/><texture "
        "type=\"bitmap\" name=\"texture\"><string name=\"filename\" value=\"glow.exr\"/>"
        "</texture><transform name=\"to_world\"><rotate z=\"1\" angle=\"90\"/></transform>"
        "</emitter>\n");
    ASSERT_EQ(s.materials.size(), 2u);
    const SceneMaterial& board = s.materials[s.material_of[0]];
    ASSERT_GE(board.emission_tex, 0);
    EXPECT_EQ(s.textures[board.emission_tex].kind, SceneTexture::Checkerboard);
    EXPECT_EQ(board.emission, glm::vec3(0.8f));  // the texture's largest value
    const SceneMaterial& ball = s.materials[s.spheres[0].material];
    ASSERT_GE(ball.emission_tex, 0);
    EXPECT_EQ(ball.emission, glm::vec3(4.0f, 1.0f, 2.0f));
    ASSERT_EQ(s.point_lights.size(), 1u);
    const PointLight& spot = s.point_lights[0];
    ASSERT_GE(spot.texture, 0);
    EXPECT_EQ(s.textures[spot.texture].width, 2);
    EXPECT_NEAR(spot.x_axis.y, 1.0f, 1e-6f);  // x turned 90 degrees about z
    EXPECT_NEAR(spot.y_axis.x, -1.0f, 1e-6f);

    DeviceScene d = prepare_scene(s);
    EXPECT_TRUE(d.features.emit_tex && d.features.spot_tex && d.features.textures);
    EXPECT_NE(d.build_options().find("-DTIDE_EMIT_TEX"), std::string::npos);
    EXPECT_NE(d.build_options().find("-DTIDE_SPOT_TEX"), std::string::npos);
    const uint32_t n = d.lights.count;
    ASSERT_EQ(n, 4u);  // two triangles, the sphere, the spot
    int triangles = 0;
    for (uint32_t i = 0; i < n; ++i) {
        const float kind = TIDE_SOA(d.light_table, n, TIDE_LIGHT_KIND, i);
        const float tex = TIDE_SOA(d.light_table, n, TIDE_LIGHT_TEX, i);
        if (kind == TIDE_LIGHT_TRIANGLE) {
            ++triangles;
            EXPECT_EQ(tex, static_cast<float>(board.emission_tex));
            // Either half of the 2 x 2 board covers both colours equally: mean 0.5.
            EXPECT_NEAR(TIDE_SOA(d.light_table, n, TIDE_LIGHT_EMIT, i), 0.5f, 0.01f);
        } else if (kind == TIDE_LIGHT_SPHERE) {
            EXPECT_EQ(tex, static_cast<float>(ball.emission_tex));
            EXPECT_EQ(TIDE_SOA(d.light_table, n, TIDE_LIGHT_UV + 3, i), 1.0f);  // quaternion w
            // The two texels each cover half the sphere (u < 1/2 and above, bilinear between).
            EXPECT_NEAR(TIDE_SOA(d.light_table, n, TIDE_LIGHT_EMIT + 2, i), 1.5f, 0.1f);
        } else {
            EXPECT_EQ(kind, static_cast<float>(TIDE_LIGHT_SPOT));
            EXPECT_EQ(tex, static_cast<float>(spot.texture));
            // The image spans the cone: its x axis over -2 tan(cutoff).
            const float k = -0.5f / std::tan(glm::radians(30.0f));
            EXPECT_NEAR(TIDE_SOA(d.light_table, n, TIDE_LIGHT_UV + 1, i), k, 1e-5f);
            EXPECT_NEAR(TIDE_SOA(d.light_table, n, TIDE_LIGHT_UV + 3, i), -k, 1e-5f);
        }
    }
    EXPECT_EQ(triangles, 2);
    // Without textured emitters: no new options, every light row untextured.
    DeviceScene plain = prepare_scene(load_body(
        "<shape type=\"rectangle\"><emitter type=\"area\"/></shape>\n<emitter type=\"spot\"/>"));
    EXPECT_FALSE(plain.features.emit_tex || plain.features.spot_tex || plain.features.textures);
    for (uint32_t i = 0; i < plain.lights.count; ++i)
        EXPECT_EQ(TIDE_SOA(plain.light_table, plain.lights.count, TIDE_LIGHT_TEX, i), -1.0f);

    std::vector<float> neg = {0.5f, -1.0f, 0.5f};
    write_image_file("neg.exr", 1, 1, 3, OIIO::TypeDesc::FLOAT, neg);
    EXPECT_HAS(body_error("<shape type=\"rectangle\"><emitter type=\"area\">\n<texture "
                          "type=\"bitmap\" name=\"radiance\"><string name=\"filename\" "
                          "value=\"neg.exr\"/></texture></emitter></shape>"),
               "err.xml:3: <texture type=\"bitmap\">: neg.exr: negative radiance in the texture");
    // A mesh file without uvs: Mitsuba cannot sample its texture (uv space), Tide says so.
    write_file("tri.ply",
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
               "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    EXPECT_HAS(body_error("<shape type=\"ply\"><string name=\"filename\" value=\"tri.ply\"/>"
                          "<emitter type=\"area\"><texture type=\"checkerboard\" "
                          "name=\"radiance\"/></emitter></shape>"),
               "a textured area emitter on a mesh without texture coordinates");
    EXPECT_HAS(body_error("<shape type=\"cube\"><emitter type=\"area\"><texture "
                          "type=\"checkerboard\" name=\"radiance\"/></emitter></shape>"),
               "a textured area emitter on a cube is not supported");
    EXPECT_NO_THROW(
        load_body("<shape type=\"ply\"><string name=\"filename\" value=\"tri.ply\"/>"
                  "<emitter type=\"area\"/></shape>"));
    auto spot_error = [](const std::string& inner) {
        return body_error(kShape + "<emitter type=\"spot\">\n" + inner + "</emitter>\n");
    };
    EXPECT_HAS(spot_error("<rgb name=\"texture\" value=\"0.5\"/>"),
               "err.xml:4: <rgb>: a spot's texture must be a nested <texture>");
    EXPECT_HAS(spot_error("<float name=\"cutoff_angle\" value=\"90\"/>\n<texture "
                          "type=\"checkerboard\" name=\"texture\"/>"),
               "err.xml:5: <texture type=\"checkerboard\">: a spot's texture needs a cutoff_angle "
               "below 90 degrees");
    EXPECT_HAS(spot_error("<texture type=\"bitmap\" name=\"texture\"><string name=\"filename\" "
                          "value=\"neg.exr\"/></texture>"),
               "negative radiance in the texture");
}

TEST(MitsubaEmitters, BadEmittersAreErrors) {
    write_image_file("sky.exr", 1, 1, 3, OIIO::TypeDesc::FLOAT, std::vector<float>(3, 1.0f));
    EXPECT_HAS(body_error(kShape + "<emitter type=\"constant\"/>\n<emitter type=\"envmap\">"
                                   "<string name=\"filename\" value=\"sky.exr\"/></emitter>"),
               "err.xml:4: <emitter type=\"envmap\">: a second environment emitter");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"point\">\n<rgb name=\"intensity\" value=\"1, "
                                   "-1, 1\"/></emitter>"),
               "err.xml:4: <rgb>: intensity: negative radiance");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"constant\">\n<rgb name=\"radiance\" "
                                   "value=\"nan\"/></emitter>"),
               "err.xml:4: <rgb>: 'nan' is not a finite number");
    EXPECT_HAS(body_error(kShape + "<shape type=\"cube\"><emitter type=\"area\">\n<spectrum "
                                   "name=\"radiance\" value=\"-2\"/></emitter></shape>"),
               "err.xml:4: <spectrum>: radiance: negative radiance");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"envmap\">\n<string name=\"filename\" "
                                   "value=\"missing.exr\"/></emitter>"),
               "err.xml:4: <string>: image file missing.exr not found");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"envmap\"/>"),
               "err.xml:3: <emitter type=\"envmap\">: filename is missing");
    write_file("not_an_image.exr", "hello");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"envmap\">\n<string name=\"filename\" "
                                   "value=\"not_an_image.exr\"/></emitter>"),
               "err.xml:4: <string>: ");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"envmap\">\n<string name=\"filename\" "
                                   "value=\"not_an_image.exr\"/></emitter>"),
               "cannot read image");
    std::vector<float> bad = {0.5f, -1.0f, 0.5f};
    write_image_file("negative.exr", 1, 1, 3, OIIO::TypeDesc::FLOAT, bad);
    EXPECT_HAS(body_error(kShape + "<emitter type=\"envmap\"><string name=\"filename\" "
                                   "value=\"negative.exr\"/></emitter>"),
               "negative radiance in the map");
    std::vector<float> nan = {0.5f, NAN, 0.5f};
    write_image_file("nan.exr", 1, 1, 3, OIIO::TypeDesc::FLOAT, nan);
    EXPECT_HAS(body_error(kShape + "<emitter type=\"envmap\"><string name=\"filename\" "
                                   "value=\"nan.exr\"/></emitter>"),
               "nan.exr: texel (0, 0) is NaN");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"envmap\"><string name=\"filename\" "
                                   "value=\"sky.exr\"/>\n<transform name=\"to_world\"><scale "
                                   "x=\"2\"/></transform></emitter>"),
               "err.xml:4: <transform>: an envmap's to_world must be a rotation");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"envmap\"><string name=\"filename\" "
                                   "value=\"sky.exr\"/>\n<float name=\"scale\" value=\"-1\"/>"
                                   "</emitter>"),
               "err.xml:4: <float>: scale must be >= 0");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"point\"><point name=\"position\" value=\"0, "
                                   "0, 0\"/><transform name=\"to_world\"/></emitter>"),
               "err.xml:3: <emitter type=\"point\">: give position or to_world, not both");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"spot\"><transform name=\"to_world\"><scale "
                                   "x=\"2\"/></transform></emitter>"),
               "a spot's to_world must rotate, translate and scale uniformly");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"spot\"><float name=\"cutoff_angle\" "
                                   "value=\"10\"/><float name=\"beam_width\" value=\"12\"/>"
                                   "</emitter>"),
               "beam_width must lie in [0, cutoff_angle]");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"directional\"><vector name=\"direction\" "
                                   "value=\"0, 0, 1\"/><transform name=\"to_world\"/></emitter>"),
               "give direction or to_world, not both");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"directional\"><vector name=\"direction\" "
                                   "value=\"0, 0, 0\"/></emitter>"),
               "the direction must not be zero");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"area\"/>"),
               "err.xml:3: <emitter type=\"area\">: an area emitter belongs in a <shape>");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"point\">\n<float name=\"power\" value=\"1\"/>"
                                   "</emitter>"),
               "err.xml:4: <emitter type=\"point\">: unsupported property 'power' (<float>)");
}
}  // namespace
}  // namespace tide

namespace tide {
namespace {
TEST(MitsubaTextures, BitmapsDecodeAsMitsuba) {
    // 8-bit RGB (sRGB-encoded unless raw), 16-bit grey, float RGB (linear).
    std::vector<uint8_t> rgb8 = {0, 128, 255, 64, 32, 16};
    write_image_file("tex8.png", 2, 1, 3, OIIO::TypeDesc::UINT8, rgb8);
    std::vector<uint16_t> grey16 = {0, 32768, 65535, 1000};
    write_image_file("tex16.png", 2, 2, 1, OIIO::TypeDesc::UINT16, grey16);
    std::vector<float> rgbf = {0.25f, 0.5f, 0.75f};
    write_image_file("texf.exr", 1, 1, 3, OIIO::TypeDesc::FLOAT, rgbf);
    auto diffuse = [](const std::string& texture_inner) {
        return "<shape type=\"cube\"><bsdf type=\"diffuse\"><texture name=\"reflectance\" "
               "type=\"bitmap\">" +
               texture_inner + "</texture></bsdf></shape>\n";
    };
    Scene s =
        load_body(diffuse("<string name=\"filename\" value=\"tex8.png\"/>") +
                  diffuse("<string name=\"filename\" value=\"tex8.png\"/><boolean name=\"raw\" "
                          "value=\"true\"/><string name=\"filter_type\" value=\"nearest\"/><string "
                          "name=\"wrap_mode\" value=\"clamp\"/>") +
                  diffuse("<string name=\"filename\" value=\"tex16.png\"/>") +
                  diffuse("<string name=\"filename\" value=\"texf.exr\"/>"));
    ASSERT_EQ(s.textures.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.materials[i].albedo_tex, i);
    const SceneTexture &a = s.textures[0], &raw = s.textures[1], &g = s.textures[2],
                       &f = s.textures[3];
    EXPECT_EQ(a.kind, SceneTexture::Bitmap);
    EXPECT_EQ(a.name, "tex8.png");
    EXPECT_EQ(a.width, 2);
    EXPECT_EQ(a.height, 1);
    for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(a.rgb[k], srgb_to_linear(rgb8[k] / 255.0f), 1e-6f) << k;
        EXPECT_NEAR(raw.rgb[k], rgb8[k] / 255.0f, 1e-6f) << k;
    }
    EXPECT_FALSE(a.nearest);
    EXPECT_FALSE(a.clamp);
    EXPECT_TRUE(raw.nearest);
    EXPECT_TRUE(raw.clamp);
    EXPECT_EQ(g.width, 2);
    EXPECT_EQ(g.height, 2);
    for (int k = 0; k < 4; ++k)  // grey: the same in r, g, b; row 0 first
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(g.rgb[3 * k + c], srgb_to_linear(grey16[k] / 65535.0f), 1e-6f);
    EXPECT_EQ(f.rgb, rgbf);
    // The material's albedo is the texture's maximum per channel (for the energy checks).
    EXPECT_NEAR(s.materials[0].albedo.r, srgb_to_linear(64 / 255.0f), 1e-6f);
    EXPECT_NEAR(s.materials[0].albedo.b, 1.0f, 1e-6f);
}

TEST(MitsubaTextures, CheckerboardsReferencesSlotsAndToUv) {
    std::vector<uint8_t> px = {10, 20, 30};
    write_image_file("small.png", 1, 1, 3, OIIO::TypeDesc::UINT8, px);
    Scene s = load_body(
        "<texture type=\"checkerboard\" id=\"check\"><rgb name=\"color0\" value=\"0.9, 0.8, "
        "0.7\"/><rgb name=\"color1\" value=\"0.1\"/><transform name=\"to_uv\"><scale x=\"4\" "
        "y=\"2\"/><translate x=\"0.5\" y=\"0.25\"/></transform></texture>\n"
        "<texture type=\"checkerboard\" id=\"unused\"/>\n"
        "<shape type=\"cube\"><bsdf type=\"plastic\"><ref name=\"diffuse_reflectance\" "
        "id=\"check\"/></bsdf></shape>\n"
        "<shape type=\"cube\"><bsdf type=\"roughplastic\"><ref name=\"diffuse_reflectance\" "
        "id=\"check\"/></bsdf></shape>\n"
        "<shape type=\"cube\"><bsdf type=\"phong\"><texture type=\"checkerboard\" "
        "name=\"diffuse_reflectance\"><rgb name=\"color0\" value=\"0.5\"/><rgb name=\"color1\" "
        "value=\"0.3\"/></texture><texture type=\"bitmap\" name=\"specular_reflectance\">"
        "<string name=\"filename\" value=\"small.png\"/><transform name=\"to_uv\"><rotate "
        "z=\"1\" angle=\"90\"/></transform></texture></bsdf></shape>\n"
        "<shape type=\"cube\"><bsdf type=\"conductor\"><texture type=\"checkerboard\" "
        "name=\"specular_reflectance\"><transform name=\"to_uv\"><matrix value=\"1 2 3 4 5 6 "
        "0 0 1\"/></transform></texture></bsdf></shape>\n"
        "<shape type=\"cube\"><bsdf type=\"diffuse\"><ref name=\"reflectance\" id=\"check\"/>"
        "</bsdf></shape>\n");
    // check (used twice: one entry), phong's two textures, the conductor's; 'unused' is not.
    ASSERT_EQ(s.textures.size(), 4u);
    const SceneTexture& c = s.textures[0];
    EXPECT_EQ(c.kind, SceneTexture::Checkerboard);
    EXPECT_EQ(c.name, "check");
    EXPECT_EQ(c.color0, glm::vec3(0.9f, 0.8f, 0.7f));
    EXPECT_EQ(c.color1, glm::vec3(0.1f));
    // Scale, then translate: u' = 4 u + 0.5, v' = 2 v + 0.25.
    glm::vec3 uv = c.to_uv * glm::vec3(1.0f, 1.0f, 1.0f);
    EXPECT_FLOAT_EQ(uv.x, 4.5f);
    EXPECT_FLOAT_EQ(uv.y, 2.25f);
    EXPECT_EQ(s.materials[0].type, TIDE_BRDF_PLASTIC);
    EXPECT_EQ(s.materials[0].albedo_tex, 0);
    EXPECT_EQ(s.materials[1].type, TIDE_BRDF_ROUGH_PLASTIC);
    EXPECT_EQ(s.materials[1].albedo_tex, 0);
    EXPECT_EQ(s.materials[2].type, TIDE_BRDF_PHONG);
    EXPECT_EQ(s.materials[2].albedo_tex, 1);
    EXPECT_EQ(s.materials[2].specular_tex, 2);
    EXPECT_EQ(s.textures[1].color0, glm::vec3(0.5f));
    EXPECT_EQ(s.textures[1].color1, glm::vec3(0.3f));
    glm::vec3 r = s.textures[2].to_uv * glm::vec3(1.0f, 0.0f, 1.0f);  // 90 degrees: u -> v
    EXPECT_NEAR(r.x, 0.0f, 1e-6f);
    EXPECT_NEAR(r.y, 1.0f, 1e-6f);
    EXPECT_EQ(s.materials[3].type, TIDE_BRDF_MIRROR);
    EXPECT_EQ(s.materials[3].specular_tex, 3);
    EXPECT_EQ(s.materials[3].albedo_tex, -1);
    glm::vec3 m = s.textures[3].to_uv * glm::vec3(1.0f, 1.0f, 1.0f);  // row-major 3x3
    EXPECT_FLOAT_EQ(m.x, 6.0f);
    EXPECT_FLOAT_EQ(m.y, 15.0f);
    EXPECT_EQ(s.textures[3].color0, glm::vec3(0.4f));  // Mitsuba's defaults
    EXPECT_EQ(s.textures[3].color1, glm::vec3(0.2f));
    EXPECT_EQ(s.materials[4].albedo_tex, 0);
}

TEST(MitsubaTextures, BadTexturesAreErrors) {
    write_image_file("tex8.png", 1, 1, 3, OIIO::TypeDesc::UINT8, std::vector<uint8_t>(3, 9));
    std::vector<float> bright = {1.5f, 0.5f, 0.5f};
    write_image_file("bright.exr", 1, 1, 3, OIIO::TypeDesc::FLOAT, bright);
    auto in_diffuse = [](const std::string& inner) {
        return body_error(
            "<shape type=\"cube\"><bsdf type=\"diffuse\">\n<texture "
            "name=\"reflectance\" type=\"bitmap\">\n" +
            inner + "</texture></bsdf></shape>\n");
    };
    EXPECT_HAS(in_diffuse("<string name=\"filename\" value=\"none.png\"/>"),
               "err.xml:4: <string>: image file none.png not found");
    EXPECT_HAS(in_diffuse(""), "err.xml:3: <texture type=\"bitmap\">: filename is missing");
    EXPECT_HAS(in_diffuse("<string name=\"filename\" value=\"bright.exr\"/>"),
               "a reflectance must lie in [0, 1]");
    EXPECT_HAS(in_diffuse("<string name=\"filename\" value=\"tex8.png\"/><string "
                          "name=\"wrap_mode\" value=\"wrapped\"/>"),
               "err.xml:4: <string>: wrap_mode must be repeat, mirror or clamp");
    EXPECT_HAS(in_diffuse("<string name=\"filename\" value=\"tex8.png\"/><string "
                          "name=\"filter_type\" value=\"cubic\"/>"),
               "filter_type must be bilinear or nearest");
    EXPECT_HAS(in_diffuse("<string name=\"filename\" value=\"tex8.png\"/><transform "
                          "name=\"to_uv\"><rotate x=\"1\" angle=\"3\"/></transform>"),
               "err.xml:4: <rotate>: texture coordinates rotate about z only");
    EXPECT_HAS(in_diffuse("<string name=\"filename\" value=\"tex8.png\"/><float name=\"gamma\" "
                          "value=\"2\"/>"),
               "err.xml:4: <texture type=\"bitmap\">: unsupported property 'gamma' (<float>)");
    // Textures in slots Tide does not texture: the error names the slot.
    EXPECT_HAS(
        body_error("<shape type=\"cube\"><bsdf type=\"roughplastic\">\n<texture "
                   "name=\"alpha\" type=\"checkerboard\"/></bsdf></shape>"),
        "err.xml:3: <texture type=\"checkerboard\">: a texture for 'alpha' is not supported");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"diffuse\">\n<texture name=\"bump\" "
                          "type=\"checkerboard\"/></bsdf></shape>"),
               "err.xml:3: <bsdf type=\"diffuse\">: unsupported property 'bump' (<texture>)");
    EXPECT_HAS(body_error(kShape + "<emitter type=\"point\">\n<texture name=\"intensity\" "
                                   "type=\"checkerboard\"/></emitter>"),
               "err.xml:4: <texture type=\"checkerboard\">: a texture for 'intensity' is not "
               "supported");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"diffuse\">\n<ref "
                          "name=\"reflectance\" id=\"nothing\"/></bsdf></shape>"),
               "err.xml:3: <ref>: no texture with id 'nothing'");
    EXPECT_HAS(body_error("<texture type=\"checkerboard\" id=\"t\"/>\n<shape type=\"cube\"><ref "
                          "id=\"t\"/></shape>"),
               "'t' is a texture, not a bsdf");
    EXPECT_HAS(body_error("<texture type=\"checkerboard\"/>"),
               "err.xml:2: <texture type=\"checkerboard\">: a texture outside a bsdf needs an id");
    EXPECT_HAS(body_error("<texture type=\"checkerboard\" id=\"a\"/>\n<bsdf type=\"diffuse\" "
                          "id=\"a\"/>"),
               "err.xml:3: <bsdf type=\"diffuse\">: id 'a' is defined twice");
    EXPECT_HAS(body_error("<texture type=\"checkerboard\" id=\"a\">\n<rgb name=\"color0\" "
                          "value=\"1.2\"/></texture>"),
               "err.xml:3: <rgb>: color0 must lie in [0, 1]");
    EXPECT_HAS(body_error("<texture type=\"noise\" id=\"a\"/>"), "unsupported texture");
    EXPECT_HAS(
        body_error("<shape type=\"cube\"><bsdf type=\"phong\">\n<texture type=\"checkerboard\" "
                   "name=\"diffuse_reflectance\"><rgb name=\"color0\" value=\"0.9\"/></texture>"
                   "<rgb name=\"specular_reflectance\" value=\"0.2\"/></bsdf></shape>"),
        "diffuse_reflectance + specular_reflectance above 1 creates energy");
}
}  // namespace
}  // namespace tide

namespace tide {
namespace {
// Every property an element does not read is an error naming file, line, element and
// property, except those that cannot change the image: a warning, with file and line.
TEST(MitsubaValidation, UnreadPropertiesAreErrorsOrWarnings) {
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"diffuse\">\n<float name=\"roughness\" "
                          "value=\"0.3\"/></bsdf></shape>"),
               "err.xml:3: <bsdf type=\"diffuse\">: unsupported property 'roughness' (<float>)");
    EXPECT_HAS(body_error("<integrator type=\"path\">\n<boolean name=\"hide_lights\" "
                          "value=\"true\"/></integrator>" +
                          kShape),
               "err.xml:3: <integrator type=\"path\">: unsupported property 'hide_lights'");
    EXPECT_HAS(body_error(std::string(kSensorHead) +
                          "<film type=\"hdrfilm\">\n<float "
                          "name=\"exposure\" value=\"1\"/></film>"
                          "</sensor>" +
                          kShape),
               "err.xml:4: <film type=\"hdrfilm\">: unsupported property 'exposure' (<float>)");
    EXPECT_HAS(body_error(std::string(kSensorHead) +
                          "<float name=\"aperture_radius\" "
                          "value=\"0.1\"/></sensor>" +
                          kShape),
               "err.xml:3: <sensor type=\"perspective\">: unsupported property "
               "'aperture_radius'");
    EXPECT_HAS(body_error("<shape type=\"cube\">\n<medium type=\"homogeneous\"/></shape>"),
               "err.xml:3: <shape type=\"cube\">: unsupported <medium> here");
    EXPECT_HAS(body_error("<shape type=\"rectangle\">\n<float name=\"radius\" value=\"1\"/>"
                          "</shape>"),
               "err.xml:3: <shape type=\"rectangle\">: unsupported property 'radius'");
    EXPECT_HAS(body_error("<shape type=\"cube\"><emitter type=\"area\">\n<rgb name=\"radiance\" "
                          "value=\"1\"/><rgb name=\"radiance\" value=\"2\"/></emitter></shape>"),
               "err.xml:3: <emitter type=\"area\">: property 'radiance' is given twice");

    std::string w = body_warnings(
        std::string("<sensor type=\"perspective\" id=\"cam\">\n") +
        "<float name=\"focus_distance\" value=\"3\"/>\n"
        "<film type=\"hdrfilm\"><string name=\"pixel_format\" value=\"rgba\"/>\n"
        "<string name=\"component_format\" value=\"float16\"/><boolean name=\"banner\" "
        "value=\"false\"/>\n<boolean name=\"sample_border\" value=\"true\"/></film>\n"
        "<sampler type=\"stratified\"><boolean name=\"jitter\" value=\"true\"/></sampler>\n"
        "</sensor>\n<shape type=\"cube\" id=\"box\"><bsdf type=\"roughplastic\">"
        "<boolean name=\"sample_visible\" value=\"true\"/></bsdf></shape>\n");
    EXPECT_HAS(w,
               "warn.xml:3: <sensor type=\"perspective\">: property 'focus_distance' (<float>) "
               "ignored: ");
    EXPECT_HAS(w,
               "warn.xml:4: <film type=\"hdrfilm\">: property 'pixel_format' (<string>) "
               "ignored: ");
    EXPECT_HAS(w, "warn.xml:5: <film type=\"hdrfilm\">: property 'component_format'");
    EXPECT_HAS(w, "warn.xml:5: <film type=\"hdrfilm\">: property 'banner'");
    EXPECT_HAS(w, "warn.xml:6: <film type=\"hdrfilm\">: property 'sample_border'");
    EXPECT_HAS(w, "warn.xml:7: <sampler type=\"stratified\">: Tide draws independent samples");
    EXPECT_HAS(w, "warn.xml:7: <sampler type=\"stratified\">: property 'jitter'");
    EXPECT_HAS(w, "warn.xml:2: <sensor type=\"perspective\">: id ignored: ");
    EXPECT_HAS(w, "warn.xml:9: <bsdf type=\"roughplastic\">: property 'sample_visible'");
    EXPECT_EQ(w.find("box"), std::string::npos) << w;  // ids on shapes are names, accepted
    EXPECT_EQ(body_warnings(kShape), "");
}

TEST(MitsubaValidation, BadValuesNameFileAndLine) {
    auto film = [](const std::string& inner) {
        return body_error(std::string(kSensorHead) + "<film type=\"hdrfilm\">\n" + inner +
                          "</film></sensor>" + kShape);
    };
    EXPECT_HAS(film("<integer name=\"width\" value=\"0\"/>"),
               "err.xml:3: <film type=\"hdrfilm\">: width and height must be 1 .. 65536");
    EXPECT_HAS(film("<integer name=\"height\" value=\"-4\"/>"), "width and height must be");
    EXPECT_HAS(film("<integer name=\"width\" value=\"65536\"/><integer name=\"height\" "
                    "value=\"8192\"/>"),
               "65536 x 8192 pixels: more than 2^28");
    EXPECT_HAS(film("<integer name=\"width\" value=\"99999999999\"/>"),
               "err.xml:4: <integer>: '99999999999' is out of the integer range");
    EXPECT_HAS(film("<integer name=\"width\" value=\"12.5\"/>"), "'12.5' is not an integer");
    auto sampler = [](const std::string& inner) {
        return body_error(std::string(kSensorHead) + "<sampler type=\"independent\">\n" + inner +
                          "</sampler></sensor>" + kShape);
    };
    EXPECT_HAS(sampler("<integer name=\"sample_count\" value=\"16777217\"/>"),
               "err.xml:3: <sampler type=\"independent\">: sample_count must be 1 .. 2^24");
    EXPECT_HAS(sampler("<integer name=\"sample_count\" value=\"0\"/>"), "sample_count must be");
    EXPECT_HAS(sampler("<integer name=\"seed\" value=\"-3\"/>"),
               "err.xml:4: <integer>: seed must be >= 0");
    EXPECT_HAS(body_error(std::string(kSensorHead) + "<sampler type=\"sobol\"/></sensor>" + kShape),
               "err.xml:3: <sampler type=\"sobol\">: unsupported sampler");
    EXPECT_HAS(
        body_error(std::string(kSensorHead) + "</sensor>\n" + kSensorHead + "</sensor>" + kShape),
        "err.xml:4: <sensor type=\"perspective\">: a second <sensor>");
    EXPECT_HAS(body_error(std::string(kSensorHead) +
                          "<film type=\"hdrfilm\"/>\n<film "
                          "type=\"hdrfilm\"/></sensor>" +
                          kShape),
               "err.xml:4: <film type=\"hdrfilm\">: a second <film>");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"diffuse\">\n<rgb name=\"reflectance\" "
                          "value=\"0.5, 1.2, 0.5\"/></bsdf></shape>"),
               "err.xml:3: <rgb>: reflectance must lie in [0, 1]");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"plastic\">\n<rgb "
                          "name=\"diffuse_reflectance\" value=\"-0.1\"/></bsdf></shape>"),
               "diffuse_reflectance must lie in [0, 1]");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"conductor\">\n<rgb "
                          "name=\"specular_reflectance\" value=\"1.5\"/></bsdf></shape>"),
               "specular_reflectance must lie in [0, 1]");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"diffuse\">\n<rgb name=\"reflectance\" "
                          "value=\"inf, 0, 0\"/></bsdf></shape>"),
               "err.xml:3: <rgb>: 'inf' is not a finite number");
    EXPECT_HAS(body_error("<shape type=\"cube\">\n<transform name=\"to_world\"><rotate x=\"1\" "
                          "angle=\"nan\"/></transform></shape>"),
               "'nan' is not a finite number");
    EXPECT_HAS(body_error("<shape type=\"cube\"><transform name=\"to_world\">\n<scale x=\"2\" "
                          "y=\"0\"/></transform></shape>"),
               "err.xml:3: <scale>: a scale of 0 collapses the shape");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"roughplastic\">\n<float "
                          "name=\"alpha\" value=\"0\"/></bsdf></shape>"),
               "err.xml:2: <bsdf type=\"roughplastic\">: alpha must be positive");
    EXPECT_HAS(body_error("<shape type=\"cube\"><bsdf type=\"phong\">\n<float name=\"exponent\" "
                          "value=\"-1\"/></bsdf></shape>"),
               "exponent must be positive");
    EXPECT_HAS(body_error("<default name=\"x\"/>" + kShape),
               "err.xml:2: <default>: a default needs name and value attributes");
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

// The shading-normal rule (kernels/shared/shade_common.h): Mitsuba scenes get Mitsuba's, Tide's
// own scenes Tide's, and the kernels differ (-DTIDE_TIDE_NORMALS) only where some triangle has
// vertex normals: a scene without any builds the same either way (generic kernels, which always
// have shading normals on, follow the scene's rule; zero normals make both rules the same).
TEST(MitsubaLoader, ShadingNormalRuleIsMitsubasAndOnlyMattersWithVertexNormals) {
    write_file("tetra.ply",
               "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
               "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
               "end_header\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n"
               "3 1 3 2\n");
    Scene smooth = load_body(
        "<shape type=\"ply\"><string name=\"filename\" "
        "value=\"tetra.ply\"/></shape>\n");
    EXPECT_EQ(smooth.normal_rule, NormalRule::Mitsuba);
    for (bool generic : {false, true}) {
        SCOPED_TRACE(generic ? "generic" : "specialized");
        DeviceScene d = prepare_scene(smooth);
        ASSERT_TRUE(d.features.shading_normals) << "computed normals";
        EXPECT_HAS(d.build_options(generic), "-DTIDE_SHADING_NORMALS");
        EXPECT_EQ(d.build_options(generic).find("TIDE_TIDE_NORMALS"), std::string::npos);
        Scene tide = smooth;
        tide.normal_rule = NormalRule::Tide;
        EXPECT_HAS(prepare_scene(tide).build_options(generic), "-DTIDE_TIDE_NORMALS");

        Scene flat = load_body(kShape), flat_tide = flat;
        flat_tide.normal_rule = NormalRule::Tide;
        EXPECT_FALSE(prepare_scene(flat).features.shading_normals);
        const std::string o = prepare_scene(flat).build_options(generic);
        EXPECT_EQ(o.find("TIDE_TIDE_NORMALS"), std::string::npos);
        // Generic kernels have shading normals on: the rule follows the scene there.
        if (!generic) EXPECT_EQ(prepare_scene(flat_tide).build_options(generic), o);
    }
    EXPECT_EQ(load_scene("cornell").normal_rule, NormalRule::Tide);
}

// An emitting mesh with vertex normals under Mitsuba's rule emits along its shading normal
// (TIDE_EMIT_SMOOTH, docs/numerics.md "Mesh normals"): its light rows carry the vertex normals
// (9 more fields); the same mesh with face normals, or under Tide's rule, keeps the 25 fields
// and kernels without it, and so does a smooth mesh that does not emit.
TEST(MitsubaLoader, SmoothEmittersUseTheirShadingNormalUnderMitsubasRule) {
    write_file("tetra-emit.ply",
               "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
               "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
               "end_header\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n"
               "3 1 3 2\n");
    auto mesh = [](const std::string& inside) {
        return "<shape type=\"ply\"><string name=\"filename\" value=\"tetra-emit.ply\"/>" + inside +
               "</shape>\n";
    };
    const std::string emitter =
        "<emitter type=\"area\"><rgb name=\"radiance\" value=\"1\"/></emitter>";
    Scene smooth = load_body(mesh(emitter));
    DeviceScene d = prepare_scene(smooth);
    EXPECT_TRUE(d.features.emit_smooth);
    EXPECT_HAS(d.build_options(false), "-DTIDE_EMIT_SMOOTH");
    EXPECT_HAS(d.build_options(true), "-DTIDE_EMIT_SMOOTH");
    ASSERT_EQ(d.lights.count, 4u);
    EXPECT_EQ(d.light_table.size(), TIDE_LIGHT_FIELDS_SMOOTH * 4u);
    for (uint32_t li = 0; li < 4u; ++li) {  // unit vertex normals, from the centre outwards
        const float* t = d.light_table.data();
        glm::vec3 n0(TIDE_SOA(t, 4u, TIDE_LIGHT_VN, li), TIDE_SOA(t, 4u, TIDE_LIGHT_VN + 1u, li),
                     TIDE_SOA(t, 4u, TIDE_LIGHT_VN + 2u, li));
        EXPECT_NEAR(glm::length(n0), 1.0f, 1e-5f);
    }
    Scene tide = smooth;
    tide.normal_rule = NormalRule::Tide;
    for (const Scene& s :
         {tide, load_body(mesh("<boolean name=\"face_normals\" value=\"true\"/>" + emitter)),
          load_body(mesh("") + "<shape type=\"sphere\">" + emitter + "</shape>\n")}) {
        DeviceScene o = prepare_scene(s);
        EXPECT_FALSE(o.features.emit_smooth);
        EXPECT_EQ(o.build_options(false).find("TIDE_EMIT_SMOOTH"), std::string::npos);
        EXPECT_EQ(o.light_table.size(), TIDE_LIGHT_FIELDS * o.lights.count);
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
// Mitsuba's principled and principledthin as their plugins read them (docs/brdfs.md,
// "Principled", "Principled thin"): specular 0.5 is eta 1.5, roughness^2 stretched by
// anisotropic, opaque (one-sided) without transmission, transmissive with it; eta and specular
// together, a texture on a float weight and weights outside [0, 1] are errors.
TEST(MitsubaValues, Principled) {
    auto bsdf = [](const std::string& b) {
        return load_body("<shape type=\"sphere\"><bsdf type=\"principled\">" + b +
                         "</bsdf></shape>\n")
            .materials.back();
    };
    SceneMaterial d = bsdf("");
    EXPECT_EQ(d.type, TIDE_BRDF_PRINCIPLED);
    EXPECT_EQ(d.flags & TIDE_BRDF_F_ONE_SIDED, TIDE_BRDF_F_ONE_SIDED);
    EXPECT_NEAR(d.ior, 1.5f, 1e-6f);
    EXPECT_FLOAT_EQ(d.alpha_x, 0.25f);
    EXPECT_EQ(d.albedo, glm::vec3(0.5f));
    SceneMaterial a = bsdf(
        "<float name=\"roughness\" value=\"0.4\"/><float "
        "name=\"anisotropic\" value=\"0.5\"/><float name=\"specular\" "
        "value=\"0\"/>");
    EXPECT_NEAR(a.alpha_x, 0.16f / std::sqrt(0.55f), 1e-6f);
    EXPECT_NEAR(a.alpha_y, 0.16f * std::sqrt(0.55f), 1e-6f);
    EXPECT_FLOAT_EQ(a.ior, 1.0f);
    SceneMaterial t = bsdf(
        "<float name=\"spec_trans\" value=\"0.5\"/><float name=\"eta\" "
        "value=\"1\"/><texture type=\"checkerboard\" name=\"base_color\"/>");
    EXPECT_EQ(t.type, TIDE_BRDF_PRINCIPLED_TRANS);
    EXPECT_EQ(t.flags & TIDE_BRDF_F_ONE_SIDED, 0u);
    EXPECT_FLOAT_EQ(t.ior, 1.001f);  // Mitsuba's: no index 1 where light passes
    EXPECT_GE(t.albedo_tex, 0);
    SceneMaterial s = bsdf(
        "<float name=\"spec_trans\" value=\"0.5\"/><float "
        "name=\"specular\" value=\"0\"/><float name=\"metallic\" "
        "value=\"1\"/>");
    EXPECT_EQ(s.type, TIDE_BRDF_PRINCIPLED);  // metallic 1: nothing passes
    EXPECT_NEAR(s.ior, principled_eta(1e-3f), 1e-6f);
    EXPECT_FLOAT_EQ(s.principled[TIDE_PRN_SPEC_TRANS], 0.5f);
    auto error = [](const std::string& b) {
        return body_error("<shape type=\"sphere\"><bsdf type=\"principled\">" + b +
                          "</bsdf></shape>\n");
    };
    EXPECT_HAS(error("<float name=\"eta\" value=\"1.4\"/><float name=\"specular\" "
                     "value=\"0.4\"/>"),
               "eta or specular, not both");
    EXPECT_HAS(error("<texture type=\"checkerboard\" name=\"roughness\"/>"),
               "a texture for 'roughness' is not supported");
    EXPECT_HAS(error("<float name=\"sheen\" value=\"1.5\"/>"), "sheen must be in [0, 1]");
    // Mitsuba's principled has no sample_visible (it refuses the file); Tide ignores it with a
    // warning, as every sampling strategy (host/scene/mitsuba_ignored.cpp).
    EXPECT_EQ(error("<boolean name=\"sample_visible\" value=\"false\"/>"), "(no error)");
    EXPECT_HAS(error("<float name=\"main_specular_sampling_rate\" value=\"0\"/>"),
               "must be positive");
    // principledthin: transmissive, diff_trans from 0 to 2 (half of it weighs the lobe), its
    // transmission's roughness scaled by 0.65 eta - 0.35; no metallic.
    auto thin = [](const std::string& b) {
        return "<shape type=\"sphere\"><bsdf type=\"principledthin\">" + b + "</bsdf></shape>\n";
    };
    SceneMaterial h = load_body(thin("<float name=\"diff_trans\" value=\"1.5\"/><float "
                                     "name=\"eta\" value=\"1.3\"/>"))
                          .materials.back();
    EXPECT_EQ(h.type, TIDE_BRDF_PRINCIPLED_THIN);
    EXPECT_EQ(h.flags & TIDE_BRDF_F_ONE_SIDED, 0u);
    EXPECT_FLOAT_EQ(h.principled[TIDE_PRN_DIFF_TRANS], 0.75f);
    float rs = (0.65f * 1.3f - 0.35f) * 0.5f;
    EXPECT_NEAR(h.principled[TIDE_PRN_THIN_AX], rs * rs, 1e-6f);
    EXPECT_HAS(body_error(thin("<float name=\"diff_trans\" value=\"2.5\"/>")),
               "diff_trans must be in [0, 2]");
    EXPECT_HAS(body_error(thin("<float name=\"metallic\" value=\"0.5\"/>")), "metallic");
}
}  // namespace
}  // namespace tide
