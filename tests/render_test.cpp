// Whole renders on the device: analytic answers (furnace), determinism, convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>

#include "error.h"
#include "render/render.h"
#include "render/wavefront.h"
#include "scene/builtin.h"
#include "test_util.h"

namespace tide {
namespace {
void expect_all_finite(const RenderResult& r) {
    EXPECT_EQ(r.nan_dropped, 0u);
    for (float v : r.film.rgb()) ASSERT_TRUE(std::isfinite(v));
}

// Furnace: a closed sphere emitting Le with Lambertian albedo a inside. Radiance is
// Le / (1 - a) everywhere. Each pixel is tested against the render's own standard error at
// family-wise significance 0.01 over all pixels (Sidak; never looser than 3 s.e.), and the
// image mean at 3 s.e.
class Furnace : public ::testing::TestWithParam<float> {};

TEST_P(Furnace, EveryPixelIsLeOverOneMinusAlbedo) {
    const float albedo = GetParam(), le = 1.0f;
    const double expected = le / (1.0 - albedo);
    Scene s = make_furnace(albedo, le);
    RenderOptions o;
    // Enough samples per pixel that the mean of the skewed path-length distribution is near
    // normal and its standard error is estimated well.
    o.width = o.height = 16;
    o.spp = 256;
    o.integrator.max_depth = 256;  // truncation bias a^256: far below the noise
    o.integrator.seed = 3;
    RenderResult r = render(s, test::device(), o);
    expect_all_finite(r);
    const size_t n = r.film.size();
    const double z = std::max(3.0, test::sidak_z(0.01, static_cast<double>(n)));
    int bad = 0;
    double sum = 0.0, var = 0.0;
    for (size_t i = 0; i < n; ++i) {
        double m = r.film.mean(i).g, se = r.film.std_error(i).g;  // grey scene: r = g = b
        ASSERT_EQ(r.film.mean(i).r, m);
        ASSERT_GT(se, 0.0);
        sum += m;
        var += se * se;
        if (std::fabs(m - expected) > z * se && ++bad <= 5)
            ADD_FAILURE() << "pixel " << i << ": " << m << " +- " << se << ", expected " << expected
                          << " (z " << z << ")";
    }
    EXPECT_EQ(bad, 0);
    double mean = sum / n, se_mean = std::sqrt(var) / n;
    EXPECT_NEAR(mean, expected, 3.0 * se_mean);
}
INSTANTIATE_TEST_SUITE_P(Albedo, Furnace, ::testing::Values(0.5f, 0.8f));

RenderOptions small_cornell(uint32_t spp, uint32_t seed) {
    RenderOptions o;
    o.width = o.height = test::small() ? 16 : 48;
    o.spp = spp;
    o.integrator.seed = seed;
    return o;
}

TEST(Determinism, SameSeedSameBitsWhateverThePoolSize) {
    Scene s = make_cornell_box();
    DeviceInfo dev = test::device();
    RenderOptions o = small_cornell(4, 11);
    o.paths = 1000;  // not a multiple of the pixel count or of the work-group size
    RenderResult a = render(s, dev, o);
    o.paths = 3000;
    RenderResult b = render(s, dev, o);
    o.paths = 0;  // the default pool: the whole render in one wave
    RenderResult c = render(s, dev, o);
    EXPECT_TRUE(test::bitwise_equal(a.film, b.film));
    EXPECT_TRUE(test::bitwise_equal(a.film, c.film));
    o.integrator.seed = 12;
    RenderResult d = render(s, dev, o);
    EXPECT_FALSE(test::bitwise_equal(a.film, d.film));
}

// The persistent pool's schedule (kernels/shared/pool.h), replayed on the host: within a
// wave [begin, end) every linear sample is traced by exactly one slot, each slot's samples come
// in increasing order, and no two slots add into one pixel of one film layer, so the film
// needs no atomics. Pools above, below and equal to the pixel count, waves that start and end
// mid-row. The control, slots that simply take every paths-th sample (one film), must share
// pixels.
TEST(PathPool, EverySampleOnceAndEveryFilmPixelOneSlot) {
    struct Case {
        uint32_t npix;
        size_t paths;
        uint64_t begin, end;
    };
    // Slot `slot`'s samples, first(slot) and then next(slot, previous), added into film layer
    // layer(slot); true where two slots add into one (layer, pixel).
    using First = std::function<uint64_t(uint32_t)>;
    using Next = std::function<uint64_t(uint32_t, uint64_t)>;
    using Layer = std::function<uint32_t(uint32_t)>;
    auto shares_pixels = [](const Case& c, size_t slots, uint32_t layers, First first, Next next,
                            Layer layer) {
        std::vector<int> traced(c.end - c.begin, 0);
        std::vector<int64_t> owner(static_cast<size_t>(layers) * c.npix, -1);
        bool shared = false;
        for (uint32_t slot = 0; slot < slots; ++slot) {
            uint64_t last = 0;
            bool started = false;
            for (uint64_t j = first(slot); j != TIDE_POOL_DONE; j = next(slot, j)) {
                EXPECT_TRUE(j >= c.begin && j < c.end) << j;
                EXPECT_TRUE(!started || j > last) << "slot " << slot;
                started = true;
                last = j;
                ++traced[j - c.begin];
                int64_t& o = owner[layer(slot) * size_t(c.npix) + j % c.npix];
                shared = shared || (o >= 0 && o != slot);
                o = slot;
            }
        }
        for (size_t i = 0; i < traced.size(); ++i)
            EXPECT_EQ(traced[i], 1) << "sample " << c.begin + i << " of " << c.npix << " pixels, "
                                    << c.paths << " paths";
        return shared;
    };
    for (const Case& c :
         {Case{64, 256, 0, 64 * 9}, Case{64, 100, 0, 64 * 7}, Case{100, 64, 37, 100 * 5 + 11},
          Case{97, 13, 5, 97 * 3}, Case{10, 10, 3, 97}, Case{1000, 999, 1500, 5999}}) {
        const Wavefront::PoolShape shape = Wavefront::pool_shape(c.paths, c.npix);
        EXPECT_LE(shape.slots(), c.paths);
        EXPECT_GT(shape.slots() * 2, std::min<size_t>(c.paths, c.npix));  // never half idle
        const PoolChunk chunk = {c.begin, c.end, shape.groups, shape.layers, c.npix, 0};
        EXPECT_FALSE(shares_pixels(
            c, shape.slots(), shape.layers, [&](uint32_t slot) { return pool_first(chunk, slot); },
            [&](uint32_t slot, uint64_t j) {
                return pool_after(chunk, slot, static_cast<uint32_t>(j / c.npix),
                                  static_cast<uint32_t>(j % c.npix));
            },
            [&](uint32_t slot) { return pool_layer(chunk, slot); }))
            << c.npix << " pixels, " << c.paths << " paths";
    }
    const Case naive{64, 100, 0, 64 * 7};
    EXPECT_TRUE(shares_pixels(
        naive, naive.paths, 1,
        [&](uint32_t slot) -> uint64_t { return slot < naive.end ? slot : TIDE_POOL_DONE; },
        [&](uint32_t, uint64_t j) -> uint64_t {
            return j + naive.paths < naive.end ? j + naive.paths : TIDE_POOL_DONE;
        },
        [](uint32_t) { return 0u; }));
}

TEST(Determinism, SplitSampleRangesMergeToTheSameBits) {
    Scene s = make_cornell_box();
    DeviceInfo dev = test::device();
    RenderOptions o = small_cornell(4, 5);
    RenderResult whole = render(s, dev, o);
    o.spp = 1;
    o.first_sample = 0;
    RenderResult first = render(s, dev, o);
    o.spp = 3;
    o.first_sample = 1;
    RenderResult rest = render(s, dev, o);
    first.film.merge(rest.film);
    EXPECT_TRUE(test::bitwise_equal(whole.film, first.film));
}

// The sort only reorders which work-item shades which slot: a path's state lives in its slot and
// every random number is a function of (seed, pixel, sample, depth), so the image must not
// change. The gallery has every BRDF type and misses (with a sort, the miss stage's; without,
// the lowest type's kernel's); a pool of 1000 paths is not a multiple
// of the sort's block (256) or of the work-group size.
TEST(Determinism, SortModesGiveTheSameBits) {
    DeviceInfo dev = test::device();
    for (Scene s : {make_gallery(), make_cornell_box()}) {
        RenderOptions o;
        o.width = 32;
        o.height = 16;
        o.spp = 2;
        o.paths = 1000;
        o.integrator.seed = 4;
        o.pipeline.sort = SortMode::None;
        RenderResult none = render(s, dev, o);
        for (SortMode m : {SortMode::Type, SortMode::Material}) {
            o.pipeline.sort = m;
            RenderResult r = render(s, dev, o);
            EXPECT_EQ(r.sort, m);
            EXPECT_TRUE(test::bitwise_equal(none.film, r.film))
                << s.name << ", --sort " << enum_name(m);
        }
    }
}

// Generic kernels (every feature on, the light count a run-time value) against the kernels
// specialized for the scene: exact, because every feature the generic build adds is a no-op
// for a scene without it (zero vertex normals give the geometric normal bit for bit, material
// texture index -1 skips the lookup, the light-kind branches pick the code the single-kind
// build runs) and the loops over lights add in the same order; the textured-emitter scenes hold
// the feature, so generic kernels run it as specialized ones do. One caveat, not met by these
// renders: same_side() under Tide's shading-normal rule (the built-ins', TIDE_TIDE_NORMALS)
// compares the sign of a sampled direction's world-space cosine with its local one; a
// direction within rounding of the horizon can then be dropped by the generic build only
// (probability about 1e-7 per sample). Mitsuba's rule (the XML scenes') drops none, and places
// a ray's origin by the same dot product as the frame's cosine (kernels/shared/shade_common.h).
TEST(Determinism, GenericKernelsGiveTheSameBits) {
    DeviceInfo dev = test::device();
    const std::string cases = std::string(TIDE_REFERENCE_DIR) + "/../mitsuba/scenes/";
    for (Scene s : {make_gallery(), make_cornell_box(), load_scene(cases + "emit-texture.xml"),
                    load_scene(cases + "spot-texture.xml")}) {
        RenderOptions o;
        o.width = 32;
        o.height = 16;
        o.spp = 2;
        o.integrator.seed = 6;
        RenderResult spec = render(s, dev, o);
        o.pipeline.kernels = KernelMode::Generic;
        RenderResult gen = render(s, dev, o);
        EXPECT_TRUE(test::bitwise_equal(spec.film, gen.film)) << s.name;
    }
}

// Low spp against 16x spp with another seed: the image means per channel agree within the
// combined standard error, at family-wise significance 0.01 over the three channels.
TEST(Cornell, LowSppAgreesWithSixteenTimesTheSamples) {
    Scene s = make_cornell_box();
    DeviceInfo dev = test::device();
    RenderResult lo = render(s, dev, small_cornell(4, 1));
    RenderResult hi = render(s, dev, small_cornell(64, 2));
    expect_all_finite(lo);
    expect_all_finite(hi);
    const double z = test::sidak_z(0.01, 3.0);
    for (int c = 0; c < 3; ++c) {
        double m[2] = {0, 0}, v[2] = {0, 0};
        const RenderResult* rs[2] = {&lo, &hi};
        for (int k = 0; k < 2; ++k) {
            const Film& f = rs[k]->film;
            for (size_t i = 0; i < f.size(); ++i) {
                m[k] += f.mean(i)[c];
                v[k] += std::pow(f.std_error(i)[c], 2.0);
            }
            m[k] /= f.size();
            v[k] /= std::pow(static_cast<double>(f.size()), 2.0);
        }
        EXPECT_GT(m[1], 0.01) << "channel " << c;  // the image is not black
        EXPECT_NEAR(m[0], m[1], z * std::sqrt(v[0] + v[1])) << "channel " << c;
    }
}

TEST(Cornell, MaxDepthOneSeesOnlyTheLight) {
    Scene s = make_cornell_box();
    RenderOptions o = small_cornell(2, 1);
    o.integrator.max_depth = 1;
    RenderResult r = render(s, test::device(), o);
    int lit = 0;
    for (size_t i = 0; i < r.film.size(); ++i) {
        glm::dvec3 m = r.film.mean(i);
        if (m.r > 0.0) {
            ++lit;
            EXPECT_LE(m.r, 17.0 + 1e-4);  // emission only, never more than Le
        }
    }
    EXPECT_GT(lit, 0);
    EXPECT_LT(lit, static_cast<int>(r.film.size() / 10));
}
}  // namespace
}  // namespace tide

namespace tide {
namespace {
// A camera at the origin looking down +z (90 degrees vertical, square film), an emitting wall
// facing it at depth 5 and, optionally, a black occluder covering the view at depth 0.9. With
// max_depth 1 a pixel sees the wall's radiance exactly (2) or nothing.
Scene clip_scene(bool occluder, float near_clip, float far_clip) {
    Scene s;
    s.name = "clip";
    uint32_t black = s.add_material(SceneMaterial{});
    SceneMaterial glow;
    glow.emission = glm::vec3(2.0f);
    uint32_t wall = s.add_material(glow);
    auto facing_camera = [&](float z, uint32_t m) {  // winding normal towards -z
        s.add_quad({-20, -20, z}, {-20, 20, z}, {20, 20, z}, {20, -20, z}, m);
    };
    facing_camera(5.0f, wall);
    if (occluder) facing_camera(0.9f, black);
    s.camera.vfov_deg = 90.0f;
    s.camera.near_clip = near_clip;
    s.camera.far_clip = far_clip;
    return s;
}

// Fraction of pixels that see the wall (radiance 2, exactly), failing on any other value.
double fraction_lit(const Scene& s) {
    RenderOptions o;
    o.width = o.height = 12;
    o.spp = 2;
    o.integrator.max_depth = 1;
    RenderResult r = render(s, test::device(), o);
    int lit = 0;
    for (size_t i = 0; i < r.film.size(); ++i) {
        double v = r.film.mean(i).r;
        EXPECT_TRUE(v == 0.0 || v == 2.0) << "pixel " << i << ": " << v;
        lit += v == 2.0;
    }
    return static_cast<double>(lit) / r.film.size();
}

// Clip distances are depths along the view axis (Mitsuba), not distances along each ray: in the
// corners (cos 0.58) the occluder at depth 0.9 is 1.56 away, beyond a near clip of 1 taken
// along the ray, and the wall at depth 5 is 8.7 away, beyond a far clip of 5.5 so taken.
TEST(Camera, NearClipCutsAwayAnOccluder) {
    EXPECT_EQ(fraction_lit(clip_scene(true, 0.0f, INFINITY)), 0.0);
    EXPECT_EQ(fraction_lit(clip_scene(true, 0.5f, INFINITY)), 0.0);
    EXPECT_EQ(fraction_lit(clip_scene(true, 1.0f, INFINITY)), 1.0);
}

TEST(Camera, FarClipRemovesAWall) {
    EXPECT_EQ(fraction_lit(clip_scene(false, 0.01f, 5.5f)), 1.0);
    EXPECT_EQ(fraction_lit(clip_scene(false, 0.01f, 4.5f)), 0.0);
    EXPECT_EQ(fraction_lit(clip_scene(false, 0.0f, INFINITY)), 1.0);
}

// A crop window renders the same samples as the full film in that window: bitwise equal pixels
// with the box filter, and with the Gaussian everywhere but within its radius (2 pixels) of the
// window's edge, where Mitsuba's filter is cut to the window (docs/numerics.md, Pixel filter):
// those pixels differ.
TEST(Camera, CropIsBitwiseAWindowOfTheFullRender) {
    for (float sigma : {0.0f, 0.5f}) {
        Scene full = make_cornell_box(), crop = full;
        full.camera.filter_stddev = crop.camera.filter_stddev = sigma;
        crop.camera.crop_x = 5;
        crop.camera.crop_y = 3;
        crop.camera.crop_width = 10;
        crop.camera.crop_height = 7;
        RenderOptions o;
        o.width = 24;
        o.height = 18;
        o.spp = 3;
        o.integrator.seed = 8;
        DeviceInfo dev = test::device();
        Film f = render(full, dev, o).film;
        RenderResult c = render(crop, dev, o);
        ASSERT_EQ(c.film.width, 10);
        ASSERT_EQ(c.film.height, 7);
        EXPECT_EQ(c.samples, 10u * 7u * 3u);
        const int edge = sigma > 0.0f ? 2 : 0;
        int edge_differs = 0;
        for (int y = 0; y < 7; ++y)
            for (int x = 0; x < 10; ++x) {
                bool same = std::memcmp(&c.film.pixels[y * 10 + x], &f.pixels[(y + 3) * 24 + 5 + x],
                                        sizeof(FilmPixel)) == 0;
                bool inner = x >= edge && x < 10 - edge && y >= edge && y < 7 - edge;
                if (inner) EXPECT_TRUE(same) << "pixel " << x << ", " << y << ", sigma " << sigma;
                edge_differs += !inner && !same;
            }
        if (sigma > 0.0f) EXPECT_GT(edge_differs, 0);
    }
}

TEST(Camera, CropWindowMustFitTheFilm) {
    Scene s = make_cornell_box();
    s.camera.crop_x = 20;
    s.camera.crop_width = s.camera.crop_height = 8;
    RenderOptions o;
    o.width = o.height = 24;  // 20 + 8 > 24
    try {
        render(s, test::device(), o);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("crop window 8x8 at (20, 0) does not fit the 24x24"),
                  std::string::npos)
            << e.what();
    }
}
}  // namespace
}  // namespace tide
