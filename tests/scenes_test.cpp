// The scenes/ library: every Mitsuba scene there loads and renders (tiny) with no NaN or Inf,
// the furnace has its analytic value, and the gallery file matches the built-in gallery.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "render/render.h"
#include "scene/builtin.h"
#include "test_util.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

TEST(Scenes, EveryXmlSceneRendersFinite) {
    int rendered = 0;
    for (const auto& e : fs::directory_iterator(TIDE_SCENE_DIR)) {
        if (e.path().extension() != ".xml") continue;
        SCOPED_TRACE(e.path().string());
        Scene s = load_scene(e.path().string());
        RenderOptions o;
        o.width = 24;
        o.height = 16;
        o.spp = 2;
        RenderResult r = render(s, test::device(), o);
        EXPECT_EQ(r.nan_dropped, 0u);
        double sum = 0.0;
        for (float v : r.film.rgb()) {
            ASSERT_TRUE(std::isfinite(v));
            sum += v;
        }
        EXPECT_GT(sum, 0.0) << "a black image";
        ++rendered;
    }
    EXPECT_GE(rendered, 8);
}

// scenes/furnace.xml: (1 - a^max_depth) / (1 - a) with a = 0.8 and max_depth 256, i.e. 5.
TEST(Scenes, FurnaceXmlHasItsAnalyticValue) {
    Scene s = load_scene(std::string(TIDE_SCENE_DIR) + "/furnace.xml");
    RenderOptions o;
    o.width = o.height = 16;
    o.spp = 64;
    o.integrator.max_depth = s.max_depth;
    RenderResult r = render(s, test::device(), o);
    Film::Summary e = r.film.summary();
    EXPECT_NEAR(e.mean, 5.0, 4.0 * e.mean_std_error + 1e-4);
}

// scenes/gallery.xml describes the built-in gallery: the same shapes and materials.
TEST(Scenes, GalleryXmlMatchesTheBuiltIn) {
    Scene x = load_scene(std::string(TIDE_SCENE_DIR) + "/gallery.xml"), b = make_gallery();
    ASSERT_EQ(x.spheres.size(), b.spheres.size());
    for (size_t i = 0; i < b.spheres.size(); ++i) {
        EXPECT_NEAR(glm::length(x.spheres[i].center - b.spheres[i].center), 0.0f, 1e-5f) << i;
        EXPECT_FLOAT_EQ(x.spheres[i].radius, b.spheres[i].radius) << i;
        const SceneMaterial &mx = x.materials[x.spheres[i].material],
                            &mb = b.materials[b.spheres[i].material];
        EXPECT_EQ(mx.type, mb.type) << i;
        // The XML's opaque BSDFs are Mitsuba's, one-sided (docs/numerics.md, "Sides"): the same
        // image for spheres seen from outside.
        EXPECT_EQ(mx.flags & ~TIDE_BRDF_F_ONE_SIDED, mb.flags) << i;
        EXPECT_NEAR(glm::length(mx.albedo - mb.albedo), 0.0f, 1e-6f) << i;
        EXPECT_NEAR(glm::length(mx.specular - mb.specular), 0.0f, 1e-6f) << i;
        EXPECT_FLOAT_EQ(mx.exponent, mb.exponent) << i;
        EXPECT_FLOAT_EQ(mx.alpha_x, mb.alpha_x) << i;
        EXPECT_FLOAT_EQ(mx.alpha_y, mb.alpha_y) << i;
        EXPECT_NEAR(mx.ior, mb.ior, 1e-6f) << i;
    }
    EXPECT_EQ(x.triangles.size(), b.triangles.size());
}
}  // namespace
}  // namespace tide
