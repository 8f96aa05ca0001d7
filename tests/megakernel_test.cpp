// The megakernel pipeline (--pipeline megakernel) against the wavefront: the same per-path code
// (kernels/shared/*_path.h), the same counter-based random numbers and fixed-point film sums,
// so the images must agree bit for bit, whatever the wave size, on scenes that cover every
// BRDF type, textures, an environment map, sphere lights and MIS.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "error.h"
#include "kernels/shared/aov.h"
#include "render/render.h"
#include "scene/builtin.h"
#include "test_util.h"

namespace tide {
namespace {
Scene scene_named(const std::string& name) {
    if (name.find(".xml") == std::string::npos) return load_scene(name);
    return load_scene(std::string(TIDE_SCENE_DIR) + "/" + name);
}

RenderOptions tiny(Pipeline p) {
    RenderOptions o;
    o.width = 24;
    o.height = 16;
    o.spp = 2;
    o.paths = 500;  // several waves, not a multiple of the pixel count or of the work-group size
    o.integrator.seed = 9;
    o.pipeline.pipeline = p;
    return o;
}

void expect_same_bits(const Scene& s, RenderOptions o, const std::string& what) {
    o.pipeline.pipeline = Pipeline::Wavefront;
    RenderResult wf = render(s, test::device(), o);
    o.pipeline.pipeline = Pipeline::Megakernel;
    o.pipeline.sort = SortMode::Auto;
    RenderResult mk = render(s, test::device(), o);
    ASSERT_EQ(mk.samples, wf.samples) << what;
    EXPECT_GT(wf.film.summary().mean, 0.0) << what;  // not a black image on both sides
    EXPECT_TRUE(test::bitwise_equal(wf.film, mk.film)) << what;
    EXPECT_EQ(wf.drops.nan_total(), mk.drops.nan_total()) << what;
    EXPECT_EQ(wf.drops.clamped, mk.drops.clamped) << what;
}

TEST(Determinism, MegakernelGivesTheWavefrontsBits) {
    for (const char* name : {"cornell", "gallery", "textured.xml", "env-lit.xml", "veach-mis.xml"})
        expect_same_bits(scene_named(name), tiny(Pipeline::Wavefront), name);
}

// Settings that change the kernels' code: other estimators, light picking by contribution,
// the firefly clamp, and the generic build.
TEST(Determinism, MegakernelGivesTheWavefrontsBitsWithOtherSettings) {
    Scene cornell = make_cornell_box();
    RenderOptions o = tiny(Pipeline::Wavefront);
    o.integrator.light_pick = LightPick::Contribution;
    o.integrator.clamp = 0.5f;
    expect_same_bits(cornell, o, "cornell, contribution picking, clamp 0.5");
    o = tiny(Pipeline::Wavefront);
    o.integrator.estimator = Estimator::Bsdf;
    expect_same_bits(cornell, o, "cornell, BRDF sampling only");
    o = tiny(Pipeline::Wavefront);
    o.pipeline.kernels = KernelMode::Generic;
    expect_same_bits(make_gallery(), o, "gallery, generic kernels");
}

// A split sample range on the megakernel merges to the wavefront's whole render.
TEST(Determinism, MegakernelSampleRangesMergeToTheWavefrontsBits) {
    Scene s = make_cornell_box();
    RenderOptions o = tiny(Pipeline::Wavefront);
    o.spp = 3;
    RenderResult whole = render(s, test::device(), o);
    o.pipeline.pipeline = Pipeline::Megakernel;
    o.spp = 1;
    RenderResult first = render(s, test::device(), o);
    o.first_sample = 1;
    o.spp = 2;
    RenderResult rest = render(s, test::device(), o);
    first.film.merge(rest.film);
    EXPECT_TRUE(test::bitwise_equal(whole.film, first.film));
}

// Mitsuba's aov integrator (the Mitsuba case's scene): the AOV sums are the wavefront's bits
// too (test::bitwise_equal compares them), also in a render split into sample ranges.
TEST(Determinism, MegakernelGivesTheWavefrontsAovBits) {
    Scene s = load_scene(std::string(TIDE_SCENE_DIR) + "/../tests/mitsuba/scenes/aov.xml");
    RenderOptions o = tiny(Pipeline::Wavefront);
    expect_same_bits(s, o, "aov.xml");
    RenderResult whole = render(s, test::device(), o);
    ASSERT_EQ(whole.film.aov.size(), whole.film.size() * TIDE_AOV_CHANNELS);
    int64_t hits = 0;  // not all misses: the camera rays hit the scene's shapes
    for (size_t i = 0; i < whole.film.size(); ++i)
        hits += whole.film.aov[i * TIDE_AOV_CHANNELS + TIDE_AOV_HIT];
    EXPECT_GT(hits, 0);
    o.pipeline.pipeline = Pipeline::Megakernel;
    o.spp = 1;
    RenderResult first = render(s, test::device(), o);
    o.first_sample = 1;
    RenderResult rest = render(s, test::device(), o);
    first.film.merge(rest.film);
    EXPECT_TRUE(test::bitwise_equal(whole.film, first.film));
}

// Mitsuba's blendbsdf (the Mitsuba case's scene: constant, textured and nested blends): extend
// chooses the component from the sample's own random numbers, so every pipeline, sort and
// kernel build renders the same bits.
TEST(Determinism, BlendsGiveTheSameBitsInEveryPipeline) {
    Scene s = load_scene(std::string(TIDE_SCENE_DIR) + "/../tests/mitsuba/scenes/blend.xml");
    RenderOptions o = tiny(Pipeline::Wavefront);
    o.pipeline.sort = SortMode::Material;
    expect_same_bits(s, o, "blend.xml, sorted by material");
    o.pipeline.sort = SortMode::None;
    o.pipeline.kernels = KernelMode::Generic;
    expect_same_bits(s, o, "blend.xml, generic kernels");
}

// Mitsuba's instances (the Mitsuba case's scene: a group of a cube, a sphere and a PLY mesh
// placed three times) through the two-level BVH: every pipeline and kernel build renders the
// same bits.
TEST(Determinism, InstancesGiveTheSameBitsInEveryPipeline) {
    Scene s = load_scene(std::string(TIDE_SCENE_DIR) + "/../tests/mitsuba/scenes/instances.xml");
    ASSERT_EQ(s.instances.size(), 3u);
    RenderOptions o = tiny(Pipeline::Wavefront);
    expect_same_bits(s, o, "instances.xml");
    o.pipeline.kernels = KernelMode::Generic;
    expect_same_bits(s, o, "instances.xml, generic kernels");
}

// A blend of two equal materials draws its choice from a dimension of its own: the image is
// the plain material's, bit for bit.
TEST(Determinism, BlendOfTwoEqualMaterialsGivesTheMaterialsBits) {
    auto scene = [](const std::string& bsdf) {
        const std::string path = (std::filesystem::temp_directory_path() /
                                  ("tide_blend_" + std::to_string(::getpid()) + ".xml"))
                                     .string();
        std::ofstream(path) << "<scene version=\"3.0.0\"><sensor type=\"perspective\"><transform "
                               "name=\"to_world\"><lookat origin=\"0, 1, 4\" target=\"0, 0, "
                               "0\"/></transform></sensor><shape type=\"sphere\">"
                            << bsdf << "</shape><emitter type=\"constant\"/></scene>";
        Scene sc = load_scene(path);
        std::remove(path.c_str());
        return sc;
    };
    const std::string d = "<bsdf type=\"roughplastic\"/>";
    Scene plain = scene(d);
    Scene blend = scene("<bsdf type=\"blendbsdf\"><float name=\"weight\" value=\"0.4\"/>" + d + d +
                        "</bsdf>");
    RenderOptions o = tiny(Pipeline::Wavefront);
    RenderResult a = render(plain, test::device(), o);
    RenderResult b = render(blend, test::device(), o);
    EXPECT_GT(a.film.summary().mean, 0.0);
    EXPECT_TRUE(test::bitwise_equal(a.film, b.film));
}

TEST(Megakernel, RefusesASortMode) {
    RenderOptions o = tiny(Pipeline::Megakernel);
    o.pipeline.sort = SortMode::Type;
    try {
        render(make_cornell_box(), test::device(), o);
        FAIL() << "no error for --sort with the megakernel";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("--sort type"), std::string::npos) << e.what();
    }
}
}  // namespace
}  // namespace tide
