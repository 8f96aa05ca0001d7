// Whole renders on the device: analytic answers (furnace), determinism, convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "render/render.h"
#include "scene/builtin.h"
#include "test_util.h"

namespace tide {
namespace {
bool bitwise_equal(const Film& a, const Film& b) {
    return a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(FilmPixel)) == 0;
}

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
    EXPECT_TRUE(bitwise_equal(a.film, b.film));
    EXPECT_TRUE(bitwise_equal(a.film, c.film));
    o.integrator.seed = 12;
    RenderResult d = render(s, dev, o);
    EXPECT_FALSE(bitwise_equal(a.film, d.film));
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
    EXPECT_TRUE(bitwise_equal(whole.film, first.film));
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
