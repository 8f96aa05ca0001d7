// The hard cases of scenes/hard/ (issue 8), each with its expected answer. Every render here
// also fails on any NaN or Inf: a sample dropped by any stage, or a non-finite pixel.
// Statistics: fixed seeds; renders compared with each other are Z-tested block by block (4 x 4
// pixels, channel mean) against their combined standard error, and pixels with a known exact
// value are Z-tested one by one, both at family-wise significance 0.01 (Sidak over the blocks
// or pixels and channels, never looser than 3 s.e.). Every block or pixel must pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "error.h"
#include "render/render.h"
#include "scene/builtin.h"
#include "test_util.h"

namespace tide {
namespace {
using glm::dvec3;
using glm::vec3;

std::string hard(const std::string& file) {
    return std::string(TIDE_SCENE_DIR) + "/hard/" + file;
}

// Every stage's drop counter is zero and every pixel is finite.
void expect_clean(const RenderResult& r) {
    EXPECT_EQ(r.nan_dropped, 0u) << "samples dropped for NaN or Inf";
    for (float v : r.film.rgb()) ASSERT_TRUE(std::isfinite(v));
}

struct Settings {
    uint32_t spp = 16, seed = 1;
    uint32_t max_depth = 0;  // 0: the scene's, else 16
    float clamp = INFINITY;
    int size = 0;  // width and height; 0: the scene's
    Precision precision = Precision::Float;
};

RenderResult render_scene(const Scene& s, const Settings& st) {
    RenderOptions o;
    o.spp = st.spp;
    o.integrator.seed = st.seed;
    o.integrator.max_depth = st.max_depth ? st.max_depth : (s.max_depth ? s.max_depth : 16);
    o.integrator.clamp = st.clamp;
    o.integrator.precision = st.precision;
    o.width = o.height = st.size;
    RenderResult r = render(s, test::device(), o);
    expect_clean(r);
    return r;
}
RenderResult render_file(const std::string& file, const Settings& st) {
    return render_scene(load_scene(hard(file)), st);
}

double channel_mean(const dvec3& v) {
    return (v.r + v.g + v.b) / 3.0;
}

using test::Exact;
using test::pixel_probes;
using test::Ray;
using test::std_error;

// Block means (4 x 4 pixels) of two renders of one size agree; `skip` leaves out blocks.
void expect_same_image(const RenderResult& a, const RenderResult& b, const char* what,
                       const std::function<bool(int, int)>& skip = {}) {
    ASSERT_EQ(a.film.width, b.film.width);
    ASSERT_EQ(a.film.height, b.film.height);
    const int k = 4, nx = a.film.width / k, ny = a.film.height / k;
    const double z = std::max(3.0, test::sidak_z(0.01, double(nx) * ny));
    int bad = 0, tested = 0;
    for (int by = 0; by < ny; ++by)
        for (int bx = 0; bx < nx; ++bx) {
            if (skip && skip(bx * k, by * k)) continue;
            double ma = 0, mb = 0, va = 0, vb = 0;
            for (int y = by * k; y < (by + 1) * k; ++y)
                for (int x = bx * k; x < (bx + 1) * k; ++x) {
                    size_t i = size_t(y) * a.film.width + x;
                    ma += channel_mean(a.film.mean(i));
                    mb += channel_mean(b.film.mean(i));
                    // Channels correlate: the channel-mean s.e. is at most the mean s.e.
                    double sa = channel_mean(std_error(a.film, i)),
                           sb = channel_mean(std_error(b.film, i));
                    va += sa * sa;
                    vb += sb * sb;
                }
            ++tested;
            double se = std::sqrt(va + vb), d = std::fabs(ma - mb);
            if (d > z * se + 1e-9 * (ma + mb) && ++bad <= 5)
                ADD_FAILURE() << what << ": block (" << bx << ", " << by << ") " << ma / (k * k)
                              << " vs " << mb / (k * k) << ", z = " << d / se;
        }
    EXPECT_EQ(bad, 0) << what;
    EXPECT_GT(tested, 0);
}

// Every pixel with exact probe values is within its tolerance (test::expect_exact_pixels).
void expect_exact(const Scene& s, const RenderResult& r, const Exact& exact, double rel,
                  int min_pixels) {
    test::expect_exact_pixels(s, r.film, exact, rel, static_cast<size_t>(min_pixels));
}

// Every pixel of r within [lo, hi] up to z s.e. (Sidak over pixels and channels).
void expect_bounded(const RenderResult& r, double lo, double hi, const char* what) {
    const double z = std::max(3.0, test::sidak_z(0.01, 3.0 * r.film.size()));
    int bad = 0;
    for (size_t i = 0; i < r.film.size(); ++i) {
        dvec3 m = r.film.mean(i), se = std_error(r.film, i);
        for (int c = 0; c < 3; ++c)
            if ((m[c] + z * se[c] + 1e-5 < lo || m[c] - z * se[c] - 1e-5 > hi) && ++bad <= 5)
                ADD_FAILURE() << what << ": pixel " << i << " channel " << c << ": " << m[c]
                              << " +- " << se[c] << " outside [" << lo << ", " << hi << "]";
    }
    EXPECT_EQ(bad, 0) << what;
}

// Scale and position --------------------------------------------------------------------------

TEST(HardScale, CornellBoxScaledOrMovedRendersAsTheOriginal) {
    Settings st;
    st.spp = 64;
    st.max_depth = 16;
    RenderResult ref = render_file("cornell-ref.xml", st);
    uint32_t seed = 2;
    for (const char* f :
         {"cornell-scale-1e-3.xml", "cornell-scale-1e4.xml", "cornell-translate-1e5.xml"}) {
        SCOPED_TRACE(f);
        st.seed = seed++;
        expect_same_image(render_file(f, st), ref, f);
    }
}

// A point light 1 degree above the plane: L = albedo / pi x I cos / r^2 on the plane.
TEST(HardScale, GrazingShadowRaysFollowTheInverseSquareLaw) {
    Scene s = load_scene(hard("grazing-shadow.xml"));
    ASSERT_EQ(s.point_lights.size(), 1u);
    const dvec3 lp(s.point_lights[0].position), in(s.point_lights[0].intensity);
    Settings st;
    st.spp = 16;
    RenderResult r = render_scene(s, st);
    Exact exact = [&](const Ray& ray) -> std::optional<dvec3> {
        if (ray.d.z >= 0) return std::nullopt;
        dvec3 p = dvec3(ray.o) + dvec3(ray.d) * (-double(ray.o.z) / ray.d.z);
        if (std::fabs(p.x) > 0.999 || std::fabs(p.y) > 0.999) return std::nullopt;
        dvec3 d = lp - p;
        double r2 = glm::dot(d, d), cos = d.z / std::sqrt(r2);
        return 0.5 / 3.14159265358979 * in * cos / r2;
    };
    expect_exact(s, r, exact, 1e-3, 500);
}

// Geometry ------------------------------------------------------------------------------------

TEST(HardGeometry, DegenerateTrianglesAndSliversLeaveNoHoles) {
    Settings st;
    st.spp = 32;
    RenderResult r = render_file("degenerate.xml", st);
    Scene s = load_scene(hard("degenerate.xml"));
    expect_exact(
        s, r, [](const Ray&) { return std::optional<dvec3>(dvec3(0.5)); }, 0.0, 32 * 32);
}

TEST(HardGeometry, NanVertexIsRejectedAtLoadNamingFileAndLine) {
    try {
        load_scene(hard("nan-vertex.xml"));
        FAIL() << "a NaN vertex was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("nan-vertex.obj:4"), std::string::npos) << e.what();
    }
}

// Shading normals -----------------------------------------------------------------------------

// The scene of `file` shaded with `rule` (shade_common.h: Mitsuba's, the default of Mitsuba
// scenes, or Tide's, --shading-normals tide).
Scene with_rule(const char* file, NormalRule rule) {
    Scene s = load_scene(hard(file));
    EXPECT_EQ(s.normal_rule, NormalRule::Mitsuba) << "a Mitsuba scene's default";
    s.normal_rule = rule;
    return s;
}

// A Lambertian plane (albedo 0.5) in a constant sky of 1, its vertex normals leaning 80
// degrees. Tide's rule: directions below the geometric surface are dropped (no leak: at most
// 0.5) and the lobe around a normal leaning 80 degrees keeps at least (1 + cos 80) / 2 of it
// above the surface (no black fringe: at least 0.5 x 0.58 = 0.29). Mitsuba's rule: a sample
// is 0.5 where the viewer is above the interpolated normal's horizon (the whole sky around it
// counts, below the plane too) and black below it (the diffuse is one-sided): no pixel above
// 0.5, and black fringes (Mitsuba 3.9.1 renders about 2.5% of the pixels below 0.05).
TEST(HardShading, BentNormalsNeitherLeakNorLeaveBlackFringes) {
    Settings st;
    st.spp = 32;
    RenderResult r = render_scene(with_rule("bent-normals.xml", NormalRule::Tide), st);
    expect_bounded(r, 0.29, 0.5, "bent normals, Tide's rule");
}
TEST(HardShading, BentNormalsUnderMitsubasRuleDoNotLeakAndTurnBlackBelowTheHorizon) {
    Settings st;
    st.spp = 32;
    RenderResult r = render_scene(with_rule("bent-normals.xml", NormalRule::Mitsuba), st);
    expect_bounded(r, 0.0, 0.5, "bent normals, Mitsuba's rule");
    const double z = std::max(3.0, test::sidak_z(0.01, 3.0 * r.film.size()));
    int dark = 0;  // pixels surely below Tide's lower bound
    for (size_t i = 0; i < r.film.size(); ++i)
        dark += r.film.mean(i).g + z * std_error(r.film, i).g < 0.29;
    EXPECT_GE(dark, 5) << "no black fringe: the viewer below the shading horizon sees light";
}

// A plane whose vertex normals point down (-z) under a viewer above it, against the same plane
// with normals up. Tide's rule turns them to the viewer's side: the upright image bit for bit,
// 0.5 everywhere. Mitsuba's rule: the viewer is below the shading horizon of a one-sided
// diffuse, so every pixel is black (Mitsuba 3.9.1 renders flipped-normals.xml black), and the
// upright plane is still 0.5.
TEST(HardShading, BackFacingShadingNormalsShadeAsTheirFrontFace) {
    Settings st;
    RenderResult up = render_scene(with_rule("upright-normals.xml", NormalRule::Tide), st),
                 down = render_scene(with_rule("flipped-normals.xml", NormalRule::Tide), st);
    ASSERT_EQ(up.film.size(), down.film.size());
    for (size_t i = 0; i < up.film.size(); ++i)
        ASSERT_EQ(std::memcmp(&up.film.pixels[i], &down.film.pixels[i], sizeof(FilmPixel)), 0)
            << "pixel " << i;
    Scene s = load_scene(hard("upright-normals.xml"));
    expect_exact(
        s, up, [](const Ray&) { return std::optional<dvec3>(dvec3(0.5)); }, 0.0, 500);
}
TEST(HardShading, BackFacingShadingNormalsUnderMitsubasRuleAreBlack) {
    Settings st;
    RenderResult up = render_scene(with_rule("upright-normals.xml", NormalRule::Mitsuba), st),
                 down = render_scene(with_rule("flipped-normals.xml", NormalRule::Mitsuba), st);
    for (size_t i = 0; i < down.film.size(); ++i) {
        const dvec3 m = down.film.mean(i);
        ASSERT_EQ(m, dvec3(0.0)) << "pixel " << i;
    }
    Scene s = load_scene(hard("upright-normals.xml"));
    expect_exact(
        s, up, [](const Ray&) { return std::optional<dvec3>(dvec3(0.5)); }, 0.0, 500);
}

// BRDF extremes -------------------------------------------------------------------------------

// Gold's Schlick F0 is 1 in red: as the exponent grows the Blinn-Phong lobe becomes a mirror
// that reflects all the red of the sky, in pixels well inside the sphere's outline (G and the
// normal vary little there).
void expect_red_mirror(const RenderResult& r, const char* file) {
    Scene s = load_scene(hard(file));
    const int w = r.film.width, h = r.film.height;
    int tested = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Ray c = pixel_probes(s, w, h, x, y)[0];
            float b = glm::dot(c.o, c.d), q = b * b - (glm::dot(c.o, c.o) - 1.0f);
            if (q < 0.5f) continue;
            ++tested;
            double red = r.film.mean(size_t(y) * w + x).r;
            EXPECT_NEAR(red, 1.0, 0.02) << "pixel (" << x << ", " << y << ")";
        }
    EXPECT_GT(tested, 100);
}

// Spheres of extreme lobes in a white furnace (sky 1): nothing passive reflects more than it
// receives, and the sky around them is 1. Modified Phong (kd 0.2, ks 0.8) also reflects at
// least its diffuse part, 0.2, of the furnace, and huge Blinn-Phong exponents approach the
// mirror (one render per file serves every check).
TEST(HardBrdf, ExtremeLobesConserveEnergyPhongKeepsItsDiffusePartBlinnApproachesTheMirror) {
    Settings st;
    st.spp = 32;
    for (const char* f :
         {"phong-5e4.xml", "phong-1e6.xml", "blinn-5e4.xml", "blinn-1e6.xml", "rough-ggx-1e-4.xml",
          "rough-beckmann-1e-4.xml", "roughplastic-1e-4.xml"}) {
        SCOPED_TRACE(f);
        const bool phong = std::strncmp(f, "phong-", 6) == 0;
        RenderResult r = render_file(f, st);
        expect_bounded(r, phong ? 0.2 : 0.0, 1.0, f);
        if (std::strncmp(f, "blinn-", 6) == 0) expect_red_mirror(r, f);
    }
}

// Roughness 1e-4 is the smooth limit for either distribution: the two renders agree.
TEST(HardBrdf, RoughnessTenThousandthIsTheSameSmoothLimitForGgxAndBeckmann) {
    Settings a, b;
    a.spp = b.spp = 32;
    b.seed = 2;
    expect_same_image(render_file("rough-ggx-1e-4.xml", a),
                      render_file("rough-beckmann-1e-4.xml", b), "ggx vs beckmann");
}

// Over a Lambertian plane (0.5) in a sky of 1, glass of index 1 is invisible: the plane is 0.5
// and the sky 1 everywhere. Index 1 + 1e-3 is nearly so (2e-3 allowed).
TEST(HardBrdf, GlassOfIndexOneIsInvisible) {
    Exact exact = [](const Ray& ray) -> std::optional<dvec3> {
        if (ray.d.y >= 0) return dvec3(1.0);
        dvec3 p = dvec3(ray.o) + dvec3(ray.d) * (-double(ray.o.y) / ray.d.y);
        if (std::fabs(std::fabs(p.x) - 3.0) < 0.01 || std::fabs(std::fabs(p.z) - 3.0) < 0.01)
            return std::nullopt;  // the plane's edge
        return dvec3(std::fabs(p.x) < 3.0 && std::fabs(p.z) < 3.0 ? 0.5 : 1.0);
    };
    Settings st;
    st.spp = 64;
    for (const char* f : {"glass-ior-1.xml", "glass-ior-1.001.xml"}) {
        SCOPED_TRACE(f);
        Scene s = load_scene(hard(f));
        expect_exact(s, render_scene(s, st), exact, std::string(f) == "glass-ior-1.xml" ? 0 : 2e-3,
                     900);
    }
}

// Dielectrics are lossless: in a white furnace every pixel is 1, whether rays refract into a
// glass sphere or are totally reflected by an air bubble in glass (max_depth unlimited).
TEST(HardBrdf, GlassAndTotalInternalReflectionConserveEnergy) {
    Settings st;
    st.spp = 16;
    for (const char* f : {"glass-furnace.xml", "glass-tir.xml"}) {
        SCOPED_TRACE(f);
        expect_bounded(render_file(f, st), 1.0 - 1e-4, 1.0 + 1e-4, f);
    }
}

// Rough glass in a white furnace (max_depth unlimited): at alpha 1e-4 the smooth limit, as
// lossless as smooth glass (every pixel 1 within 2e-3 and its noise: Russian roulette makes
// some); at GGX alpha 0.6 never above 1 (the facets' masking loses light at every meeting of
// the surface, many inside the sphere: its pixels fall to about 0.3). Both are in
// HardPrecision's cases too (float against double).
TEST(HardBrdf, RoughGlassInAWhiteFurnaceLosesOnlyWhatMaskingRemoves) {
    Settings st;
    st.spp = 16;
    expect_bounded(render_file("roughglass-1e-4.xml", st), 1.0 - 2e-3, 1.0 + 1e-4,
                   "roughglass-1e-4");
    expect_bounded(render_file("roughglass-furnace.xml", st), 0.0, 1.0, "roughglass-furnace");
}

TEST(HardBrdf, GrazingCameraOverAGlossyPlane) {
    Settings st;
    st.spp = 32;
    RenderResult r = render_file("grazing-glossy.xml", st);
    expect_bounded(r, 0.0, 1.0, "grazing glossy");
    // The lower half of the image is the plane: lit, no black pixels (self-intersection).
    for (int y = r.film.height / 2 + 1; y < r.film.height; ++y)
        for (int x = 0; x < r.film.width; ++x)
            EXPECT_GT(channel_mean(r.film.mean(size_t(y) * r.film.width + x)), 0.05)
                << "pixel (" << x << ", " << y << ")";
}

// Lights --------------------------------------------------------------------------------------

// The point light lies on the floor: the floor gets no direct light (it sees the light at
// 90 degrees), the wall albedo / pi x I cos / r^2.
TEST(HardLights, PointLightOnASurface) {
    Scene s = load_scene(hard("point-light-on-surface.xml"));
    ASSERT_EQ(s.point_lights.size(), 1u);
    const dvec3 lp(s.point_lights[0].position), in(s.point_lights[0].intensity);
    Settings st;
    st.spp = 16;
    RenderResult r = render_scene(s, st);
    Exact exact = [&](const Ray& ray) -> std::optional<dvec3> {
        double tf = ray.d.y < 0 ? -double(ray.o.y) / ray.d.y : 1e30;
        double tw = ray.d.z < 0 ? (-1.0 - ray.o.z) / ray.d.z : 1e30;
        dvec3 o(ray.o), d(ray.d);
        if (tf < tw) {
            dvec3 p = o + d * tf;
            if (std::fabs(p.x) > 1.99 || p.z > 1.99) return std::nullopt;
            return dvec3(0.0);
        }
        dvec3 p = o + d * tw;
        if (std::fabs(p.x) > 1.99 || p.y < 0.01 || p.y > 1.99) return std::nullopt;
        dvec3 l = lp - p;
        double r2 = glm::dot(l, l), cos = l.z / std::sqrt(r2);
        return 0.5 / 3.14159265358979 * in * cos / r2;
    };
    expect_exact(s, r, exact, 1e-3, 300);
}

TEST(HardLights, ZeroAreaEmitterIsIgnoredWithAWarning) {
    Scene s = load_scene(hard("zero-area-emitter.xml"));
    Settings st;
    st.spp = 64;
    testing::internal::CaptureStderr();
    RenderResult r = render_scene(s, st);
    std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("1 emitting triangle(s) of zero area ignored"), std::string::npos) << err;
    st.seed = 2;
    expect_same_image(r, render_file("cornell-ref.xml", st), "zero-area emitter");
}

// Seen from a few radii, a sphere light is a point light of intensity pi r^2 L. The pixel
// that may see the sphere itself (and the blocks around it) is left out.
TEST(HardLights, TinyVeryBrightLightIsItsPointLight) {
    Scene s = load_scene(hard("tiny-light.xml"));
    ASSERT_EQ(s.spheres.size(), 1u);
    Settings st;
    st.spp = 64;
    RenderResult tiny = render_scene(s, st);
    st.seed = 2;
    RenderResult point = render_file("tiny-light-ref.xml", st);
    Camera c = make_camera(s.camera, tiny.film.width, tiny.film.height);
    vec3 d = s.spheres[0].center - vec3(c.pos_x, c.pos_y, c.pos_z), fwd(c.fwd_x, c.fwd_y, c.fwd_z);
    d /= glm::dot(d, fwd);
    float sx = 0.5f * (1.0f + glm::dot(d, vec3(c.right_x, c.right_y, c.right_z)) /
                                  glm::dot(vec3(c.right_x, c.right_y, c.right_z),
                                           vec3(c.right_x, c.right_y, c.right_z)));
    float ty =
        0.5f * (1.0f - glm::dot(d, vec3(c.up_x, c.up_y, c.up_z)) /
                           glm::dot(vec3(c.up_x, c.up_y, c.up_z), vec3(c.up_x, c.up_y, c.up_z)));
    int px = int(sx * tiny.film.width), py = int(ty * tiny.film.height);
    expect_same_image(tiny, point, "tiny light vs point light", [&](int x, int y) {
        return px >= x - 1 && px < x + 5 && py >= y - 1 && py < y + 5;
    });
}

// The same seed with and without --clamp: the paths are the same, so per pixel the clamped
// mean plus the energy the clamp removed is the unclamped mean (channel means).
TEST(HardLights, TinyVeryBrightLightClampRemovesWhatItReports) {
    Scene s = load_scene(hard("tiny-light.xml"));
    Settings st;
    st.spp = 16;
    RenderResult full = render_scene(s, st);
    st.clamp = 1.0f;
    RenderResult clamped = render_scene(s, st);
    EXPECT_GT(clamped.film.clamp_report().fraction(), 0.01);
    for (size_t i = 0; i < full.film.size(); ++i) {
        const FilmPixel& p = clamped.film.pixels[i];
        double removed = double(p.clamped) / TIDE_FILM_SUM_SCALE / double(p.count);
        double a = channel_mean(clamped.film.mean(i)) + removed,
               b = channel_mean(full.film.mean(i));
        ASSERT_NEAR(a, b, 1e-4 * b + 1e-5) << "pixel " << i;
    }
}

TEST(HardLights, NoLightIsExactlyBlack) {
    RenderResult r = render_file("no-light.xml", Settings{});
    for (const FilmPixel& p : r.film.pixels) {
        ASSERT_EQ(p.sum_r | p.sum_g | p.sum_b | p.sq_r | p.sq_g | p.sq_b, 0);
        ASSERT_EQ(p.count, 16);
    }
}

TEST(HardLights, CameraInsideAClosedObjectSeesNoLight) {
    RenderResult r = render_file("camera-inside.xml", Settings{});
    for (const FilmPixel& p : r.film.pixels) {
        ASSERT_EQ(p.sum_r | p.sum_g | p.sum_b, 0) << "light leaked into the cube";
        ASSERT_EQ(p.count, 16);
    }
}
// Counters -----------------------------------------------------------------------------------

// A light of radiance 3e38 (finite, the largest float order): its next-event contributions
// overflow to Inf in the shade kernel, which ends those paths and counts them there; nothing
// non-finite reaches connect or accumulate, and the image stays finite.
TEST(HardCounters, InfinitiesAreCountedInTheStageThatMadeThem) {
    Scene s = make_cornell_box();
    for (SceneMaterial& m : s.materials)
        if (m.emission != vec3(0.0f)) m.emission = vec3(3e38f);
    RenderOptions o;
    o.width = o.height = 16;
    o.spp = 4;
    RenderResult r = render(s, test::device(), o);
    EXPECT_GT(r.drops.nan_shade, 0u);
    EXPECT_EQ(r.drops.nan_connect, 0u);
    EXPECT_EQ(r.drops.nan_accumulate, 0u);
    EXPECT_EQ(r.nan_dropped, r.drops.nan_shade);
    EXPECT_LE(r.drops.nan_shade, r.samples);
    for (float v : r.film.rgb()) ASSERT_TRUE(std::isfinite(v));
}

TEST(HardCounters, ClampedSamplesAreCountedOnlyWithAClamp) {
    Scene s = load_scene(hard("tiny-light.xml"));
    Settings st;
    st.spp = 4;
    EXPECT_EQ(render_scene(s, st).drops.clamped, 0u);
    st.clamp = 1.0f;
    RenderResult r = render_scene(s, st);
    EXPECT_GT(r.drops.clamped, r.samples / 100);
    EXPECT_LE(r.drops.clamped, r.samples);
}

// Precision ----------------------------------------------------------------------------------

// The hard cases a test renders: every scene of scenes/hard/ but the include of the Cornell
// variants and the NaN vertex (rejected at load), and the tiny light with the firefly clamp.
struct HardCase {
    std::string name, file;
    float clamp = INFINITY;
};
std::vector<HardCase> hard_cases() {
    std::vector<HardCase> cases;
    for (const auto& e : std::filesystem::directory_iterator(hard(""))) {
        const std::string stem = e.path().stem().string();
        if (e.path().extension() != ".xml" || stem == "cornell-parts" || stem == "nan-vertex")
            continue;
        cases.push_back({stem, e.path().filename().string()});
    }
    std::sort(cases.begin(), cases.end(),
              [](const HardCase& a, const HardCase& b) { return a.name < b.name; });
    cases.push_back({"tiny-light --clamp 1", "tiny-light.xml", 1.0f});
    return cases;
}

// The double-precision build of the kernels (--precision double) renders every hard case
// clean (no sample dropped for NaN or Inf, every pixel finite), and the float build agrees
// with it within noise: block means (4 x 4 pixels) Z-tested at family-wise significance 0.01
// per case (expect_same_image). Both use the same seed and the same float random numbers, so
// most paths are the same and their difference is far below the noise; treating the two
// renders as independent (variance of the difference = sum of the variances) only widens the
// test where they are positively correlated, so the test is conservative. 16 x 16 pixels, 4 spp.
// One test per case (HardPrecision/HardPrecisionCase.DoubleRendersCleanAndFloatAgreesWithIt/
// <case>), so that
// CTest spreads their kernel builds over its jobs.
void PrintTo(const HardCase& c, std::ostream* os) {
    *os << c.name;
}
class HardPrecisionCase : public ::testing::TestWithParam<HardCase> {};
TEST_P(HardPrecisionCase, DoubleRendersCleanAndFloatAgreesWithIt) {
    const HardCase& c = GetParam();
    Settings st;
    st.spp = 4;
    st.size = 16;
    st.clamp = c.clamp;
    Scene s = load_scene(hard(c.file));
    RenderResult f = render_scene(s, st);  // expect_clean on both
    st.precision = Precision::Double;
    RenderResult d = render_scene(s, st);
    EXPECT_EQ(d.samples, f.samples);
    expect_same_image(f, d, c.name.c_str());
}
INSTANTIATE_TEST_SUITE_P(HardPrecision, HardPrecisionCase, ::testing::ValuesIn(hard_cases()),
                         [](const ::testing::TestParamInfo<HardCase>& info) {
                             std::string n = info.param.name;
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });
TEST(HardPrecision, EveryCaseIsTested) {
    EXPECT_GE(hard_cases().size(), 28u);  // 27 scenes and the clamp (when written)
}

// The double kernels' path state takes 8 bytes per real field: more bytes per path than float.
TEST(HardPrecision, DoublePathStateIsWider) {
    Settings st;
    st.spp = 1;
    st.size = 8;
    Scene s = load_scene(hard("cornell-ref.xml"));
    RenderResult f = render_scene(s, st);
    st.precision = Precision::Double;
    RenderResult d = render_scene(s, st);
    EXPECT_GT(d.bytes_per_path, f.bytes_per_path);
    EXPECT_LT(d.bytes_per_path, 2 * f.bytes_per_path);  // uint fields and queues stay 4 bytes
}
}  // namespace
}  // namespace tide
