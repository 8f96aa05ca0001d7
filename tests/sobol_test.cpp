// The Owen-scrambled Sobol sampler (kernels/shared/sobol.h): its direction numbers, the
// (0, k, 2)-net property of the scrambled points, stratification of every dimension, the same
// values from OpenCL and C++, and whole renders: the same mean as the independent sampler, and
// a lower error on a smooth case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "cl/program.h"
#include "kernels/shared/sobol.h"
#include "render/render.h"
#include "scene/builtin.h"
#include "test_util.h"

namespace tide {
namespace {
// Direction numbers by the Sobol recurrence (Joe and Kuo's new-joe-kuo-6.21201: dimension 2 is
// s 1, a 0, m 1); s 0: dimension 1, the van der Corput sequence.
std::vector<uint32_t> joe_kuo(int s, uint32_t a, std::vector<uint32_t> m) {
    std::vector<uint32_t> v(33);
    for (int k = 1; k <= 32; ++k) {
        if (s == 0) {
            v[k] = 1u << (32 - k);
            continue;
        }
        if (k <= s) {
            v[k] = m[k - 1] << (32 - k);
            continue;
        }
        uint32_t x = v[k - s] ^ (v[k - s] >> s);
        for (int j = 1; j < s; ++j)
            if ((a >> (s - 1 - j)) & 1u) x ^= v[k - j];
        v[k] = x;
    }
    return {v.begin() + 1, v.end()};
}

// Dimensions 0 and 1 against the XOR of the direction numbers of the index bits.
TEST(Sobol, DimensionsZeroAndOneAreSobols) {
    const std::vector<uint32_t> v0 = joe_kuo(0, 0, {}), v1 = joe_kuo(1, 0, {1});
    EXPECT_EQ(v1[3], 0xf0000000u);  // the table of Burley's listing: 0x80000000, 0xc0000000,
    EXPECT_EQ(v1[4], 0x88000000u);  // 0xa0000000, 0xf0000000, 0x88000000, ...
    std::mt19937 rng(7);
    for (int n = 0; n < 100000; ++n) {
        uint32_t i = n < 1024 ? uint32_t(n) : uint32_t(rng());
        uint32_t x0 = 0, x1 = 0;
        for (int b = 0; b < 32; ++b)
            if ((i >> b) & 1u) {
                x0 ^= v0[b];
                x1 ^= v1[b];
            }
        ASSERT_EQ(sobol_dimension0(i), x0) << i;
        ASSERT_EQ(sobol_dimension1(i), x1) << i;
    }
}

// sobol_point2's shortcut is the plain formula: the shuffled index, each dimension scrambled.
TEST(Sobol, PointIsTheScrambledSobolPoint) {
    std::mt19937 rng(3);
    for (int n = 0; n < 100000; ++n) {
        uint32_t index = rng(), shuffle = rng(), scramble = rng();
        uint32_t i = nested_uniform_scramble(index, shuffle);
        Uint2 p = sobol_point2(index, shuffle, scramble);
        ASSERT_EQ(p.x,
                  nested_uniform_scramble(sobol_dimension0(i), sobol_hash_combine(scramble, 0u)));
        ASSERT_EQ(p.y,
                  nested_uniform_scramble(sobol_dimension1(i), sobol_hash_combine(scramble, 1u)));
    }
}

uint32_t component(const Uint4& u, int d) {
    return d == 0 ? u.x : d == 1 ? u.y : d == 2 ? u.z : u.w;
}

// Whether 2^k points (x, y), as 32-bit fractions, put exactly one point in every elementary
// interval 2^-a x 2^-(k-a): a (0, k, 2)-net in base 2.
bool is_net(const std::vector<std::pair<uint32_t, uint32_t>>& p, int k) {
    const uint32_t n = 1u << k;
    if (p.size() != n) return false;
    for (int a = 0; a <= k; ++a) {
        std::vector<int> count(n, 0);
        for (const auto& [px, py] : p) {
            uint64_t x = uint64_t(px) >> (32 - a), y = uint64_t(py) >> (32 - (k - a));
            if (++count[(x << (k - a)) | y] > 1) return false;
        }
    }
    return true;
}

// Dims (dx, dy) of the first 2^k Sobol points of one key.
bool is_net(uint32_t seed, uint32_t pixel, uint32_t bounce, uint32_t group, int k, int dx, int dy) {
    std::vector<std::pair<uint32_t, uint32_t>> p;
    for (uint32_t i = 0; i < (1u << k); ++i) {
        Uint4 q = sobol_bits4(seed, pixel, i, bounce, group);
        p.push_back({component(q, dx), component(q, dy)});
    }
    return is_net(p, k);
}

struct Key {
    uint32_t seed, pixel, bounce, group;
};
const Key kKeys[] = {
    {0, 0, 0, 0},   {0, 1, 0, 1}, {7, 12345, 3, 2}, {99, 777, 1, 0}, {123456789, 65535, 15, 1},
    {5, 4242, 7, 2}};

// Each group's two 2D points: (a, b) and (c, d), for the light group (b, c) and (a, d).
TEST(Sobol, EveryPairOfEveryGroupIsA0k2Net) {
    for (const Key& key : kKeys) {
        const bool light = key.group == TIDE_RNG_LIGHT;
        const int pairs[2][2] = {{light ? 1 : 0, light ? 2 : 1}, {light ? 0 : 2, 3}};
        for (const auto& d : pairs)
            for (int k = 0; k <= 10; ++k)
                EXPECT_TRUE(is_net(key.seed, key.pixel, key.bounce, key.group, k, d[0], d[1]))
                    << "k " << k << ", dims " << d[0] << d[1] << ", group " << key.group;
    }
}

// A negative control of the net test: the independent sampler's first 2^k points of a pixel
// are not nets (for k >= 2 at these fixed seeds; a random set is a net with tiny probability).
TEST(Sobol, IndependentPointsAreNoNets) {
    for (const Key& key : kKeys)
        for (int k = 2; k <= 10; ++k) {
            std::vector<std::pair<uint32_t, uint32_t>> p;
            for (uint32_t i = 0; i < (1u << k); ++i) {
                Rand4 r = rand4(key.seed, key.pixel, i, key.bounce, key.group);
                p.push_back({uint32_t(r.a * 4294967296.0), uint32_t(r.b * 4294967296.0)});
            }
            EXPECT_FALSE(is_net(p, k)) << "k " << k;
        }
}

// Every dimension alone is a (0, 1)-sequence: 2^k points, one in each interval of 2^-k.
TEST(Sobol, EveryDimensionIsStratified) {
    for (const Key& key : kKeys)
        for (int d = 0; d < 4; ++d)
            for (int k = 0; k <= 10; ++k) {
                std::set<uint32_t> cells;
                for (uint32_t i = 0; i < (1u << k); ++i)
                    cells.insert(
                        uint64_t(component(
                            sobol_bits4(key.seed, key.pixel, i, key.bounce, key.group), d)) >>
                        (32 - k));
                EXPECT_EQ(cells.size(), 1u << k) << "dim " << d << ", k " << k;
            }
}

// The scramble is on: other pixels, groups, bounces and seeds give other points, and none is
// the plain Sobol point.
TEST(Sobol, ScramblesDifferPerPixelGroupBounceAndSeed) {
    std::set<uint32_t> first;
    for (uint32_t pixel = 0; pixel < 16; ++pixel)
        for (uint32_t group = 0; group < 3; ++group)
            for (uint32_t bounce = 0; bounce < 4; ++bounce)
                for (uint32_t seed = 0; seed < 2; ++seed)
                    first.insert(sobol_bits4(seed, pixel, 0, bounce, group).x);
    EXPECT_GT(first.size(), 16u * 3 * 4 * 2 - 2);  // 384 keys; a collision or two is chance
    int plain = 0;
    for (uint32_t i = 0; i < 64; ++i) plain += sobol_bits4(0, 3, i, 0, 0).x == sobol_dimension0(i);
    EXPECT_LT(plain, 4);
}

// The values the kernels draw (sample_rand4 built with TIDE_SOBOL) are the C++ ones, bit for bit.
TEST(Sobol, OpenCLGivesTheCppValues) {
    DeviceInfo dev = test::device();
    cl::Context ctx(dev.device);
    cl::CommandQueue q(ctx, dev.device);
    std::ifstream f(TIDE_TEST_KERNEL_DIR "/sobol_test.cl");
    std::stringstream ss;
    ss << f.rdbuf();
    cl::Program prog = build_program_source(
        ctx, dev.device, assemble_source_text("tests/kernels/sobol_test.cl", ss.str()),
        "-DTIDE_SOBOL");
    const uint32_t n = 1u << 14, seed = 42;
    cl::Buffer bits(ctx, CL_MEM_WRITE_ONLY, 16 * n), u(ctx, CL_MEM_WRITE_ONLY, 16 * n);
    cl::Kernel k(prog, "sobol_values");
    k.setArg(0, seed);
    k.setArg(1, n);
    k.setArg(2, bits);
    k.setArg(3, u);
    q.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(n), cl::NDRange(64));
    std::vector<uint32_t> b(4 * n);
    std::vector<float> r(4 * n);
    q.enqueueReadBuffer(bits, CL_FALSE, 0, 16 * n, b.data());
    q.enqueueReadBuffer(u, CL_TRUE, 0, 16 * n, r.data());
    int bad = 0;
    for (uint32_t i = 0; i < n; ++i) {
        uint32_t pixel = (i * 7919u) % 4099u, sample = i % 1031u, bounce = i % 5u, group = i % 3u;
        Uint4 want = sobol_bits4(seed, pixel, sample, bounce, group);
        Rand4 w = sobol_rand4(seed, pixel, sample, bounce, group);
        uint32_t wb[4] = {want.x, want.y, want.z, want.w};
        float wu[4] = {w.a, w.b, w.c, w.d};
        for (int d = 0; d < 4; ++d) {
            bad += b[4 * i + d] != wb[d];
            bad += std::memcmp(&r[4 * i + d], &wu[d], 4) != 0;
        }
    }
    EXPECT_EQ(bad, 0);
}

RenderOptions cornell(uint32_t spp, uint32_t seed, Sampler sampler) {
    RenderOptions o;
    o.width = o.height = test::small() ? 16 : 32;
    o.spp = spp;
    o.integrator.seed = seed;
    o.integrator.sampler = sampler;
    return o;
}

// Sample indices are absolute with Sobol too: [0, 4) merged with [4, 16) is [0, 16) bit for
// bit; and the image is not the independent sampler's.
TEST(Sobol, SplitSampleRangesMergeToTheSameBits) {
    Scene s = make_cornell_box();
    DeviceInfo dev = test::device();
    RenderOptions o = cornell(16, 5, Sampler::Sobol);
    RenderResult whole = render(s, dev, o);
    o.spp = 4;
    RenderResult first = render(s, dev, o);
    o.spp = 12;
    o.first_sample = 4;
    RenderResult rest = render(s, dev, o);
    first.film.merge(rest.film);
    EXPECT_TRUE(test::bitwise_equal(whole.film, first.film));
    RenderResult indep = render(s, dev, cornell(16, 5, Sampler::Independent));
    EXPECT_FALSE(test::bitwise_equal(whole.film, indep.film));
}

// Per channel, the image means of a Sobol and an independent render of the Cornell box agree
// within z times the combined standard error, at family-wise significance 0.001 over the three
// channels (Sidak). Each pixel has its own scramble, so pixel means are independent; the
// per-pixel standard error from the sample variance is conservative for scrambled nets.
TEST(Sobol, CornellMeanAgreesWithTheIndependentSampler) {
    Scene s = make_cornell_box();
    DeviceInfo dev = test::device();
    RenderResult a = render(s, dev, cornell(64, 1, Sampler::Sobol));
    RenderResult b = render(s, dev, cornell(64, 2, Sampler::Independent));
    EXPECT_EQ(a.nan_dropped, 0u);
    const double z = test::sidak_z(0.001, 3.0);
    for (int c = 0; c < 3; ++c) {
        double m[2] = {0, 0}, v[2] = {0, 0};
        const Film* fs[2] = {&a.film, &b.film};
        for (int k = 0; k < 2; ++k) {
            for (size_t i = 0; i < fs[k]->size(); ++i) {
                m[k] += fs[k]->mean(i)[c];
                v[k] += std::pow(fs[k]->std_error(i)[c], 2.0);
            }
            m[k] /= fs[k]->size();
            v[k] /= std::pow(static_cast<double>(fs[k]->size()), 2.0);
        }
        EXPECT_GT(m[0], 0.01) << "channel " << c;
        EXPECT_NEAR(m[0], m[1], z * std::sqrt(v[0] + v[1])) << "channel " << c;
    }
}

double mse(const Film& f, const Film& ref) {
    double e = 0.0;
    for (size_t i = 0; i < f.size(); ++i)
        for (int c = 0; c < 3; ++c) e += std::pow(f.mean(i)[c] - ref.mean(i)[c], 2.0);
    return e / (3.0 * f.size());
}

// Direct light only (max depth 2) of the Cornell box, a smooth integrand per pixel (pixel
// jitter, a point on the area light): at 64 spp the Sobol image has a lower MSE against a
// 4096-spp independent reference than the independent one has, at fixed seeds (deterministic).
TEST(Sobol, LowerErrorThanIndependentOnDirectLight) {
    Scene s = make_cornell_box();
    DeviceInfo dev = test::device();
    auto opts = [](uint32_t spp, uint32_t seed, Sampler sm) {
        RenderOptions o = cornell(spp, seed, sm);
        o.width = o.height = 24;
        o.integrator.max_depth = 2;
        return o;
    };
    RenderResult ref = render(s, dev, opts(4096, 9, Sampler::Independent));
    RenderResult sob = render(s, dev, opts(64, 1, Sampler::Sobol));
    RenderResult ind = render(s, dev, opts(64, 1, Sampler::Independent));
    const double e_sob = mse(sob.film, ref.film), e_ind = mse(ind.film, ref.film);
    std::printf("direct light, 64 spp: MSE sobol %.3g, independent %.3g (ratio %.2f)\n", e_sob,
                e_ind, e_ind / e_sob);
    EXPECT_LT(e_sob, e_ind);
}
}  // namespace
}  // namespace tide
