// Normal and bump maps (kernels/shared/perturb.h) and the derivatives they read (dp/du, dp/dv of
// triangles and spheres, the bitmap's gradient), compiled as C++: against finite differences,
// and a normal-mapped Lambert against values Mitsuba 3.9.1 computed for the same inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>
#include <vector>

#include "error.h"
#include "kernels/shared/brdf_basic.h"
#include "kernels/shared/geometry.h"
#include "kernels/shared/perturb.h"
#include "kernels/shared/sphere.h"
#include "kernels/shared/texture.h"
#include "render/render.h"
#include "scene/device_scene.h"
#include "scene/mitsuba_loader.h"
#include "test_util.h"

namespace tide {
namespace {
void expect_near(Vec3 a, Vec3 b, float tol, const char* what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

// dp/du and dp/dv of a triangle map a step in uv to the step of the point: p(uv0 + du) - p(uv0)
// for the linear map through the corners.
TEST(SurfaceDerivatives, TriangleMatchesItsUvMap) {
    Triangle t{0.2f, -0.1f, 0.4f, 1.3f, 0.2f, -0.3f, -0.4f, 1.1f, 0.6f};
    const float uv[6] = {0.1f, 0.2f, 0.9f, 0.3f, 0.4f, 0.8f};
    Vec3 dpdu, dpdv;
    tri_dp_duv(t, uv[0], uv[1], uv[2], uv[3], uv[4], uv[5], &dpdu, &dpdv);
    // Corner k: p_k = p0 + dp/du (u_k - u0) + dp/dv (v_k - v0).
    for (int k = 1; k < 3; ++k) {
        Vec3 p = v_add(tri_v0(t), v_add(v_scale(dpdu, uv[2 * k] - uv[0]),
                                        v_scale(dpdv, uv[2 * k + 1] - uv[1])));
        expect_near(p, k == 1 ? tri_v1(t) : tri_v2(t), 1e-5f, "corner");
    }
    // No uv area: the barycentric parameterization.
    tri_dp_duv(t, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, &dpdu, &dpdv);
    expect_near(dpdu, v_sub(tri_v1(t), tri_v0(t)), 0.0f, "degenerate dp/du");
    expect_near(dpdv, v_sub(tri_v2(t), tri_v0(t)), 0.0f, "degenerate dp/dv");
}

// The sphere's derivatives are those of p(u, v) = r (sin th cos ph, sin th sin ph, cos th) with
// ph = 2 pi u, th = pi v (Mitsuba's uv, sphere_u and sphere_v).
TEST(SurfaceDerivatives, SphereMatchesItsUvMap) {
    const double r = 0.7, h = 1e-4;
    auto point = [&](double u, double v) {
        double th = TIDE_PI * v, ph = 2 * TIDE_PI * u;
        return vec3(float(r * std::sin(th) * std::cos(ph)), float(r * std::sin(th) * std::sin(ph)),
                    float(r * std::cos(th)));
    };
    for (double u : {0.1, 0.37, 0.8})
        for (double v : {0.15, 0.5, 0.9}) {
            Vec3 l = v_scale(point(u, v), float(1 / r)), dpdu, dpdv;
            EXPECT_NEAR(sphere_u(l), u, 1e-5);
            EXPECT_NEAR(sphere_v(l), v, 1e-5);
            sphere_dp_duv(l, float(r), &dpdu, &dpdv);
            Vec3 fu = v_scale(v_sub(point(u + h, v), point(u - h, v)), float(0.5 / h));
            Vec3 fv = v_scale(v_sub(point(u, v + h), point(u, v - h)), float(0.5 / h));
            expect_near(dpdu, fu, 2e-3f, "dp/du");
            expect_near(dpdv, fv, 2e-3f, "dp/dv");
        }
    Vec3 dpdu, dpdv;
    sphere_dp_duv(vec3(0, 0, 1), 2.0f, &dpdu, &dpdv);  // the pole: Mitsuba's fixed dp/dv
    expect_near(dpdv, vec3(2.0f * TIDE_PI, 0, 0), 1e-5f, "pole");
}

// A bitmap's gradient is the derivative of its bilinear lookup (tex_eval) inside a texel cell,
// through the to_uv map; nearest filtering has none.
TEST(TextureGradient, IsTheDerivativeOfTheBilinearLookup) {
    const int w = 5, h = 4;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> texels(3 * w * h);
    for (float& x : texels) x = unit(rng);
    // One bitmap, repeat, to_uv = rotate and scale: u' = 1.2 u - 0.5 v + 0.1, v' = 0.4 u + 0.9 v.
    std::vector<uint32_t> info = {TIDE_TEX_BITMAP, 0u, uint32_t(w), uint32_t(h), 0u};
    std::vector<float> params(TIDE_TEXF_FIELDS, 0.0f);
    const float m[6] = {1.2f, -0.5f, 0.1f, 0.4f, 0.9f, 0.0f};
    for (int k = 0; k < 6; ++k) params[TIDE_TEXF_UV + k] = m[k];
    float env = 0.0f;
    auto lum = [&](float u, float v) {
        return tex_luminance(tex_eval(info.data(), params.data(), texels.data(), 1, &env, 0, u, v));
    };
    const float d = 1e-3f;
    int compared = 0;
    for (int i = 0; i < 20; ++i) {
        float u = unit(rng) * 3.0f - 1.0f, v = unit(rng) * 3.0f - 1.0f;
        Vec3 g = tex_grad(info.data(), params.data(), texels.data(), 1, &env, 0, u, v);
        float fu = (lum(u + d, v) - lum(u - d, v)) / (2 * d);
        float fv = (lum(u, v + d) - lum(u, v - d)) / (2 * d);
        // A step may cross a cell edge, where the gradient jumps: compare where both one-sided
        // differences agree.
        float fu1 = (lum(u + d, v) - lum(u, v)) / d, fv1 = (lum(u, v + d) - lum(u, v)) / d;
        if (std::fabs(fu - fu1) > 0.05f || std::fabs(fv - fv1) > 0.05f) continue;
        EXPECT_NEAR(g.x, fu, 0.02f) << u << " " << v;
        EXPECT_NEAR(g.y, fv, 0.02f) << u << " " << v;
        ++compared;
    }
    EXPECT_GE(compared, 10);
    info[TIDE_TEXI_FLAGS] = TIDE_TEX_F_NEAREST;
    Vec3 g = tex_grad(info.data(), params.data(), texels.data(), 1, &env, 0, 0.3f, 0.6f);
    EXPECT_EQ(g.x, 0.0f);
    EXPECT_EQ(g.y, 0.0f);
}

// Mitsuba 3.9.1's normalmap around a white diffuse, on a rectangle turned 30 degrees about z and
// stretched 2x along x (n0 = z, dp/du = (2 sqrt 3, 2, 0)), the map one texel (0.7, 0.35, 0.9):
// f cos for the viewer wi and the light wo given in the shading frame (s, t, n) = ((cos 30,
// sin 30, 0), (-sin 30, cos 30, 0), z), Mitsuba's values; `flags` the map's and `twosided` 1:
// twosided around the map, 2: the map around twosided.
struct MitsubaValue {
    uint32_t flags;
    int twosided;
    float wi[3], wo[3], f;
};
const MitsubaValue kMitsuba[] = {
    {0, 0, {0.2822163f, -0.1881442f, 0.9407209f}, {0.7620008f, 0.1270001f, 0.6350006f}, 0.256831f},
    {0, 0, {0.2822163f, -0.1881442f, 0.9407209f}, {-0.2540003f, 0.8890009f, 0.3810004f}, 0.0f},
    {0, 0, {0.2822163f, -0.1881442f, 0.9407209f}, {0.0f, -0.9284767f, 0.3713907f}, 0.181317f},
    {0,
     0,
     {-0.8650248f, 0.4805693f, 0.1441708f},
     {0.7620008f, 0.1270001f, 0.6350006f},
     0.07999655f},
    {0,
     0,
     {-0.8650248f, 0.4805693f, 0.1441708f},
     {-0.2540003f, 0.8890009f, 0.3810004f},
     0.2127788f},
    {0, 0, {-0.8650248f, 0.4805693f, 0.1441708f}, {0.0f, -0.9284767f, 0.3713907f}, 0.005848916f},
    {TIDE_BRDF_F_NO_SHADOWING,
     0,
     {0.2822163f, -0.1881442f, 0.9407209f},
     {0.7620008f, 0.1270001f, 0.6350006f},
     0.2613901f},
    {TIDE_BRDF_F_NO_SHADOWING,
     0,
     {-0.8650248f, 0.4805693f, 0.1441708f},
     {-0.2540003f, 0.8890009f, 0.3810004f},
     0.2271094f},
    {TIDE_BRDF_F_NO_FLIP,
     0,
     {0.2822163f, -0.1881442f, 0.9407209f},
     {0.0f, -0.9284767f, 0.3713907f},
     0.181317f},
    {TIDE_BRDF_F_NO_FLIP,
     0,
     {-0.8650248f, 0.4805693f, 0.1441708f},
     {-0.2540003f, 0.8890009f, 0.3810004f},
     0.0f},
    {0,
     1,
     {0.2822163f, -0.1881442f, -0.9407209f},
     {0.7620008f, 0.1270001f, -0.6350006f},
     0.256831f},
    {0,
     1,
     {-0.8650248f, 0.4805693f, -0.1441708f},
     {-0.2540003f, 0.8890009f, -0.3810004f},
     0.2127788f},
    {0, 1, {-0.8650248f, 0.4805693f, -0.1441708f}, {0.0f, -0.9284767f, 0.3713907f}, 0.0f},
    {0,
     2,
     {0.2822163f, -0.1881442f, -0.9407209f},
     {0.7620008f, 0.1270001f, -0.6350006f},
     0.07999655f},
    {0,
     2,
     {-0.8650248f, 0.4805693f, -0.1441708f},
     {-0.2540003f, 0.8890009f, -0.3810004f},
     0.2127788f},
    {0, 2, {0.2822163f, -0.1881442f, -0.9407209f}, {0.0f, -0.9284767f, 0.3713907f}, 0.0f},
};

TEST(NormalMap, LambertMatchesMitsuba) {
    const float c30 = std::sqrt(3.0f) / 2;
    Vec3 s = vec3(c30, 0.5f, 0), t = vec3(-0.5f, c30, 0), n0 = vec3(0, 0, 1);
    Vec3 dpdu = vec3(2 * std::sqrt(3.0f), 2, 0);
    expect_near(base_tangent(n0, dpdu), s, 1e-6f, "tangent");
    auto world = [&](const float* l) {
        return v_add(v_add(v_scale(s, l[0]), v_scale(t, l[1])), v_scale(n0, l[2]));
    };
    Vec3 nl = vec3(2 * 0.7f - 1, 2 * 0.35f - 1, 2 * 0.9f - 1);
    BrdfParams white{};
    white.kd = vec3(1, 1, 1);
    for (const MitsubaValue& c : kMitsuba) {
        uint32_t flags = TIDE_BRDF_F_NORMAL_MAP | c.flags;
        if (c.twosided == 2) flags |= TIDE_BRDF_F_TWOSIDED_INSIDE;
        Perturb pt;
        Vec3 wo = world(c.wi), wl = world(c.wo);  // Tide's wo is the viewer, Mitsuba's wi
        Frame f = perturbed_frame(flags, nl, s, t, n0, dpdu, wo, &pt);
        EXPECT_NEAR(v_length2(f.n), 1.0f, 1e-5f);
        EXPECT_NEAR(v_dot(f.t, f.n), 0.0f, 1e-6f);
        EXPECT_NEAR(v_dot(f.b, f.n), 0.0f, 1e-6f);
        float value = lambert_eval(white, frame_to_local(f, wo), frame_to_local(f, wl)).x *
                      perturb_weight(pt, wl);
        EXPECT_NEAR(value, c.f, 2e-6f + 1e-5f * c.f)
            << "flags " << c.flags << " twosided " << c.twosided << " wi " << c.wi[0] << " "
            << c.wi[1] << " " << c.wi[2] << " wo " << c.wo[0] << " " << c.wo[1] << " " << c.wo[2];
    }
}

// Mitsuba's frame of a normal map: its tangent is (1, 0, 0) of the base frame made orthogonal
// to the normal, so a map of (0, 0, 1) keeps the base frame exactly, and an anisotropic BRDF's
// axes follow dp/du.
TEST(NormalMap, FlatMapKeepsTheBaseFrame) {
    Vec3 s = vec3(0.6f, 0.8f, 0), t = vec3(-0.8f, 0.6f, 0), n0 = vec3(0, 0, 1);
    Perturb pt;
    Frame f = perturbed_frame(TIDE_BRDF_F_NORMAL_MAP, vec3(0, 0, 1), s, t, n0, s,
                              v_normalize(vec3(0.2f, 0.1f, 1)), &pt);
    expect_near(f.t, s, 1e-6f, "s");
    expect_near(f.b, t, 1e-6f, "t");
    expect_near(f.n, n0, 1e-6f, "n");
    EXPECT_FLOAT_EQ(perturb_weight(pt, v_normalize(vec3(0.9f, 0, 0.1f))), 1.0f);  // alpha 0
}

// A bump map of heights h = a u on a flat panel with dp/du = (L, 0, 0), dp/dv = (0, M, 0): the
// normal of (L, 0, s a) x (0, M, 0), i.e. along (-s a, 0, L).
TEST(BumpMap, LinearHeightTiltsTheNormalAlongU) {
    const float L = 1.3f, M = 0.7f, a = 2.0f, scale = 0.25f;
    Vec3 s = vec3(1, 0, 0), t = vec3(0, 1, 0), n0 = vec3(0, 0, 1);
    Vec3 nl = bump_normal(vec3(scale * a, 0, 0), vec3(L, 0, 0), vec3(0, M, 0), s, t, n0, n0);
    Vec3 want = v_normalize(vec3(-scale * a, 0, L));
    expect_near(v_normalize(nl), want, 1e-6f, "bump normal");
    // Turned to the geometric side whatever the orientation of dp/dv.
    nl = bump_normal(vec3(scale * a, 0, 0), vec3(L, 0, 0), vec3(0, -M, 0), s, t, n0, n0);
    EXPECT_GT(nl.z, 0.0f);
}

const std::string kCases = TIDE_REFERENCE_DIR "/../mitsuba/scenes";

// Writes `body` into a scene file (a camera, a sky, a point light around it); TEX stands for the
// case's normal map in a <texture name="normalmap">, HEIGHT for its height map.
std::string scene_file(const std::string& body) {
    namespace fs = std::filesystem;
    std::string b = body;
    const std::pair<const char*, std::string> subs[] = {
        {"TEX", "<texture type=\"bitmap\" name=\"normalmap\"><string name=\"filename\" value=\"" +
                    kCases +
                    "/textures/domes.png\"/><boolean name=\"raw\" value=\"true\"/></texture>"},
        {"HEIGHT", "<texture type=\"bitmap\" name=\"h\"><string name=\"filename\" value=\"" +
                       kCases + "/textures/ridges.png\"/></texture>"}};
    for (const auto& [key, text] : subs)
        for (size_t at; (at = b.find(key)) != std::string::npos;) b.replace(at, strlen(key), text);
    fs::path path = fs::temp_directory_path() / ("tide_perturb_" + std::to_string(::getpid()));
    std::ofstream(path)
        << "<scene version=\"3.0.0\"><sensor type=\"perspective\"><transform name=\"to_world\">"
           "<lookat origin=\"0, 0, 4\" target=\"0, 0, 0\" up=\"0, 1, 0\"/></transform></sensor>"
           "<emitter type=\"constant\"><rgb name=\"radiance\" value=\"0.2\"/></emitter>"
           "<emitter type=\"point\"><point name=\"position\" x=\"-2\" y=\"2\" z=\"2\"/></emitter>\n"
        << b << "</scene>";
    return path.string();
}

// The scene of `file` (removed after loading): the megakernel and the generic kernels give the
// specialized wavefront's bits.
void expect_same_bits_in_every_pipeline(const std::string& file, uint32_t seed) {
    Scene s = load_mitsuba(file, {});
    std::filesystem::remove(file);
    DeviceInfo dev = test::device();
    RenderOptions o;
    o.width = 24;
    o.height = 16;
    o.spp = 2;
    o.paths = 500;  // one layer of 384 slots: each traces both of its samples (refills)
    o.integrator.seed = seed;
    RenderResult wf = render(s, dev, o);
    EXPECT_GT(wf.film.summary().mean, 0.0);
    o.pipeline.pipeline = Pipeline::Megakernel;
    EXPECT_TRUE(test::bitwise_equal(wf.film, render(s, dev, o).film)) << "megakernel";
    o.pipeline.pipeline = Pipeline::Wavefront;
    o.pipeline.kernels = KernelMode::Generic;
    EXPECT_TRUE(test::bitwise_equal(wf.film, render(s, dev, o).film)) << "generic";
}

// A normal-mapped diffuse panel and a bump-mapped rough conductor sphere: the megakernel and
// the generic kernels give the specialized wavefront's bits.
TEST(Determinism, NormalAndBumpMapsGiveTheSameBitsInEveryPipeline) {
    std::string file = scene_file(
        "<shape type=\"rectangle\"><transform name=\"to_world\"><translate x=\"-1\"/></transform>"
        "<bsdf type=\"normalmap\">TEX<bsdf type=\"diffuse\"/></bsdf></shape>"
        "<shape type=\"sphere\"><point name=\"center\" x=\"1\" y=\"0\" z=\"0\"/><bsdf "
        "type=\"bumpmap\">HEIGHT<bsdf type=\"roughconductor\"/></bsdf></shape>");
    expect_same_bits_in_every_pipeline(file, 4);
}

// What the loader refuses, with the element named.
std::string load_error(const std::string& bsdf) {
    std::string file = scene_file("<shape type=\"rectangle\">" + bsdf + "</shape>");
    std::string what = "(no error)";
    try {
        load_mitsuba(file, {});
    } catch (const Error& e) {
        what = e.what();
    }
    std::filesystem::remove(file);
    return what;
}
#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(NormalMap, UnsupportedNestingsAndTexturesAreErrors) {
    EXPECT_HAS(load_error("<bsdf type=\"normalmap\">TEX</bsdf>"),
               "normalmap needs a nested <bsdf>");
    EXPECT_HAS(load_error("<bsdf type=\"normalmap\"><bsdf type=\"diffuse\"/></bsdf>"),
               "normalmap needs the texture 'normalmap'");
    EXPECT_HAS(load_error("<bsdf type=\"normalmap\">TEX<bsdf type=\"dielectric\"/></bsdf>"),
               "normalmap around a transmissive BSDF is not supported");
    EXPECT_HAS(load_error("<bsdf type=\"normalmap\">TEX<bsdf type=\"normalmap\">TEX<bsdf "
                          "type=\"diffuse\"/></bsdf></bsdf>"),
               "a normalmap or bumpmap inside another is not supported");
    EXPECT_HAS(load_error("<bsdf type=\"twosided\"><bsdf type=\"normalmap\">TEX<bsdf "
                          "type=\"twosided\"><bsdf type=\"diffuse\"/></bsdf></bsdf></bsdf>"),
               "twosided around a map around a twosided is not supported");
    EXPECT_HAS(load_error("<bsdf type=\"bumpmap\"><bsdf type=\"diffuse\"/></bsdf>"),
               "bumpmap needs a nested texture");
    EXPECT_HAS(load_error("<bsdf type=\"bumpmap\"><texture type=\"checkerboard\"/><bsdf "
                          "type=\"diffuse\"/></bsdf>"),
               "bumpmap needs a bitmap");
    EXPECT_HAS(load_error("<bsdf type=\"bumpmap\">TEX<texture type=\"checkerboard\"/><bsdf "
                          "type=\"diffuse\"/></bsdf>"),
               "bumpmap takes one texture");
    EXPECT_HAS(load_error("<bsdf type=\"normalmap\">TEX<bsdf type=\"diffuse\"/><float "
                          "name=\"scale\" value=\"2\"/></bsdf>"),
               "unsupported property 'scale'");
    // The ones that load: both nestings of twosided, a bumpmap's texture of any name.
    EXPECT_EQ(load_error("<bsdf type=\"twosided\"><bsdf type=\"normalmap\">TEX<bsdf "
                         "type=\"roughplastic\"/></bsdf></bsdf>"),
              "(no error)");
    EXPECT_EQ(load_error("<bsdf type=\"bumpmap\">TEX<float name=\"scale\" value=\"0.3\"/><bsdf "
                         "type=\"twosided\"><bsdf type=\"diffuse\"/></bsdf></bsdf>"),
              "(no error)");
}

// The flags and texture a map leaves on the material, as the kernels read them.
TEST(NormalMap, LoaderSetsTheMaterialsMap) {
    Scene s = load_mitsuba(kCases + "/bumpmap.xml", {{"scale", "0.3"}});
    ASSERT_EQ(s.materials.size(), 4u);
    for (const SceneMaterial& m : s.materials) {
        EXPECT_TRUE(m.flags & TIDE_BRDF_F_BUMP_MAP) << m.name;
        EXPECT_FLOAT_EQ(m.bump_scale, 0.3f);
        EXPECT_GE(m.map_tex, 0);
    }
    EXPECT_TRUE(s.materials[1].flags & TIDE_BRDF_F_ONE_SIDED);   // bumpmap around diffuse
    EXPECT_FALSE(s.materials[2].flags & TIDE_BRDF_F_ONE_SIDED);  // twosided around bumpmap
    EXPECT_TRUE(s.materials[3].flags & TIDE_BRDF_F_TWOSIDED_INSIDE);
    EXPECT_TRUE(s.materials[3].flags & TIDE_BRDF_F_NO_SHADOWING);
    EXPECT_FALSE(s.materials[3].flags & TIDE_BRDF_F_ONE_SIDED);
}
// A mask around a normalmap or bumpmap (docs/brdfs.md, "Null and mask"): the material keeps
// both its opacity and its map, the kernels get TIDE_MASK_PERTURB only then (not for a scene
// with a mask and a map on different materials), and a map around a mask is still refused.
TEST(MaskAroundMap, LoaderKeepsTheOpacityAndTheMap) {
    auto load = [](const std::string& body) {
        std::string file = scene_file(body);
        Scene s = load_mitsuba(file, {});
        std::filesystem::remove(file);
        return s;
    };
    Scene s = load(
        "<shape type=\"rectangle\"><bsdf type=\"mask\"><float name=\"opacity\" value=\"0.3\"/>"
        "<bsdf type=\"normalmap\">TEX<bsdf type=\"diffuse\"/></bsdf></bsdf></shape>"
        "<shape type=\"sphere\"><bsdf type=\"mask\"><bsdf type=\"twosided\"><bsdf "
        "type=\"bumpmap\">HEIGHT<bsdf type=\"roughconductor\"/></bsdf></bsdf></bsdf></shape>");
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_FLOAT_EQ(s.materials[0].opacity, 0.3f);
    EXPECT_TRUE(s.materials[0].flags & TIDE_BRDF_F_NORMAL_MAP);
    EXPECT_TRUE(s.materials[0].flags & TIDE_BRDF_F_ONE_SIDED);
    EXPECT_FLOAT_EQ(s.materials[1].opacity, 0.5f);
    EXPECT_TRUE(s.materials[1].flags & TIDE_BRDF_F_BUMP_MAP);
    EXPECT_FALSE(s.materials[1].flags & TIDE_BRDF_F_ONE_SIDED);
    DeviceScene d = prepare_scene(s);
    EXPECT_TRUE(d.features.mask_perturb);
    EXPECT_HAS(d.build_options(), "-DTIDE_MASK_PERTURB");
    DeviceScene apart = prepare_scene(
        load("<shape type=\"rectangle\"><bsdf type=\"mask\"><bsdf type=\"diffuse\"/></bsdf>"
             "</shape><shape type=\"sphere\"><bsdf type=\"normalmap\">TEX<bsdf "
             "type=\"diffuse\"/></bsdf></shape>"));
    EXPECT_TRUE(apart.features.mask && apart.features.normal_map);
    EXPECT_FALSE(apart.features.mask_perturb);
    EXPECT_EQ(apart.build_options().find("TIDE_MASK_PERTURB"), std::string::npos);
    EXPECT_EQ(apart.build_options(true).find("TIDE_MASK_PERTURB"), std::string::npos);
    EXPECT_HAS(load_error("<bsdf type=\"normalmap\">TEX<bsdf type=\"mask\"><bsdf "
                          "type=\"diffuse\"/></bsdf></bsdf>"),
               "normalmap around a null or mask is not supported");
}

// Every pixel of a 16 x 16, 4 spp render of s is the sky of scene_file (0.2), exactly.
void expect_only_sky(const Scene& s, const std::string& what) {
    RenderOptions o;
    o.width = 16;
    o.height = 16;
    o.spp = 4;
    RenderResult r = render(s, test::device(), o);
    for (size_t i = 0; i < r.film.size(); ++i)
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(r.film.mean(i)[c], 0.2, 1e-6) << what << " " << i;
}

// A crossing of a masked map goes straight on with weight 1, whatever the perturbed frame:
// behind masks of opacity 0 around a normal-mapped and a bump-mapped diffuse that fill the
// view, every sample sees the sky (0.2) and nothing else (the point light's shadow rays carry
// the nested BSDF times 0). Weighting the crossing with the map's shadowing function or
// testing it against the perturbed normal, as the map's own directions are, darkens it.
TEST(MaskAroundMap, ACrossingGoesStraightOnWithWeightOne) {
    std::string file = scene_file(
        "<shape type=\"rectangle\"><transform name=\"to_world\"><scale x=\"5\" y=\"10\"/>"
        "<translate x=\"-5\"/></transform><bsdf type=\"mask\"><float name=\"opacity\" "
        "value=\"0\"/><bsdf type=\"normalmap\">TEX<bsdf type=\"diffuse\"/></bsdf></bsdf></shape>"
        "<shape type=\"rectangle\"><transform name=\"to_world\"><scale x=\"5\" y=\"10\"/>"
        "<translate x=\"5\"/></transform><bsdf type=\"mask\"><float name=\"opacity\" "
        "value=\"0\"/><bsdf type=\"bumpmap\">HEIGHT<float name=\"scale\" value=\"4\"/><bsdf "
        "type=\"diffuse\"/></bsdf></bsdf></shape>");
    Scene s = load_mitsuba(file, {});
    std::filesystem::remove(file);
    expect_only_sky(s, "");
}

// The same on a mesh with vertex normals (a PLY quad whose normals lean 40 degrees), under both
// shading-normal rules: Tide's (TIDE_TIDE_NORMALS, which turns and checks directions against
// the geometric side) lets a crossing through with weight 1 too.
TEST(MaskAroundMap, ACrossingGoesStraightOnUnderEitherNormalRule) {
    namespace fs = std::filesystem;
    const fs::path ply =
        fs::temp_directory_path() / ("tide_mask_quad_" + std::to_string(::getpid()) + ".ply");
    std::ofstream(ply) << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                          "property float y\nproperty float z\nproperty float nx\n"
                          "property float ny\nproperty float nz\nproperty float u\n"
                          "property float v\nelement face 2\nproperty list uchar int "
                          "vertex_indices\nend_header\n"
                          "-10 -10 0 0.64 0 0.77 0 0\n10 -10 0 -0.64 0 0.77 1 0\n"
                          "10 10 0 0 0.64 0.77 1 1\n-10 10 0 0 -0.64 0.77 0 1\n"
                          "3 0 1 2\n3 0 2 3\n";
    for (const char* map : {"<bsdf type=\"normalmap\">TEX", "<bsdf type=\"bumpmap\">HEIGHT"})
        for (NormalRule rule : {NormalRule::Mitsuba, NormalRule::Tide}) {
            std::string file =
                scene_file("<shape type=\"ply\"><string name=\"filename\" value=\"" + ply.string() +
                           "\"/><bsdf type=\"mask\"><float name=\"opacity\" value=\"0\"/>" + map +
                           "<bsdf type=\"diffuse\"/></bsdf></bsdf></shape>");
            Scene s = load_mitsuba(file, {});
            fs::remove(file);
            s.normal_rule = rule;
            expect_only_sky(s, map + std::string(rule == NormalRule::Tide ? ", Tide's rule" : ""));
        }
    fs::remove(ply);
}

// The masked maps render the same bits in the megakernel and with the generic kernels.
TEST(Determinism, MasksAroundMapsGiveTheSameBitsInEveryPipeline) {
    std::string file = scene_file(
        "<shape type=\"rectangle\"><transform name=\"to_world\"><translate x=\"-1\"/></transform>"
        "<bsdf type=\"mask\"><float name=\"opacity\" value=\"0.6\"/><bsdf "
        "type=\"normalmap\">TEX<bsdf type=\"diffuse\"/></bsdf></bsdf></shape>"
        "<shape type=\"sphere\"><point name=\"center\" x=\"1\" y=\"0\" z=\"0\"/><bsdf "
        "type=\"mask\"><bsdf type=\"bumpmap\">HEIGHT<bsdf type=\"roughconductor\"/></bsdf>"
        "</bsdf></shape>");
    expect_same_bits_in_every_pipeline(file, 5);
}
}  // namespace
}  // namespace tide
