// Light transport estimators that must agree: MIS, next-event estimation only and BRDF
// sampling only, cosine and uniform hemisphere sampling, the three light-pick strategies, and
// Russian roulette on and off. Renders are compared block by block (8 x 8 pixels): a Z-test of
// the difference against the combined standard error at family-wise significance 0.01 (Sidak
// over the blocks); at least 99% of blocks must pass. Also: the light-pick probability a
// sample is weighted with is the probability of picking that light, and picking frequencies
// match it (chi-square), and --clamp inf is bitwise the unclamped render.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "kernels/shared/light_bvh.h"
#include "kernels/shared/lights.h"
#include "render/render.h"
#include "scene/builtin.h"
#include "scene/device_scene.h"
#include "scene/materials.h"
#include "test_util.h"

namespace tide {
namespace {
struct Blocks {
    std::vector<double> mean, se;  // per block, channel mean
};

Blocks render_blocks(const Scene& s, const IntegratorSettings& in, int size, uint32_t spp) {
    RenderOptions o;
    o.width = o.height = size;
    o.spp = spp;
    o.integrator = in;
    RenderResult r = render(s, test::device(), o);
    EXPECT_EQ(r.nan_dropped, 0u);
    const int b = 8, nb = size / b;
    Blocks out;
    for (int by = 0; by < nb; ++by)
        for (int bx = 0; bx < nb; ++bx) {
            double sum = 0.0, var = 0.0;
            for (int y = by * b; y < (by + 1) * b; ++y)
                for (int x = bx * b; x < (bx + 1) * b; ++x) {
                    size_t i = static_cast<size_t>(y) * size + x;
                    glm::dvec3 m = r.film.mean(i), se = r.film.std_error(i);
                    sum += (m.r + m.g + m.b) / 3.0;
                    double s_l = (se.r + se.g + se.b) / 3.0;  // conservative (channels correlate)
                    var += s_l * s_l;
                }
            out.mean.push_back(sum / (b * b));
            out.se.push_back(std::sqrt(var) / (b * b));
        }
    return out;
}

void expect_agree(const Blocks& a, const Blocks& b, const char* what) {
    ASSERT_EQ(a.mean.size(), b.mean.size());
    const double z = test::sidak_z(0.01, static_cast<double>(a.mean.size()));
    size_t pass = 0;
    for (size_t i = 0; i < a.mean.size(); ++i) {
        double se = std::sqrt(a.se[i] * a.se[i] + b.se[i] * b.se[i]);
        bool ok = std::fabs(a.mean[i] - b.mean[i]) <= z * se + 1e-9;
        pass += ok;
        if (!ok)
            std::printf("%s: block %zu %.5g vs %.5g (se %.2g, z %.2f)\n", what, i, a.mean[i],
                        b.mean[i], se, std::fabs(a.mean[i] - b.mean[i]) / se);
    }
    EXPECT_GE(pass, static_cast<size_t>(std::ceil(0.99 * a.mean.size())))
        << what << ": " << pass << " of " << a.mean.size() << " blocks agree";
}

IntegratorSettings settings(uint32_t seed) {
    IntegratorSettings s;
    s.seed = seed;
    s.max_depth = 8;
    return s;
}

TEST(Estimators, MisNeeAndBsdfAgreeOnTheCornellBox) {
    Scene s = make_cornell_box();
    IntegratorSettings mis = settings(1), nee = settings(2), bsdf = settings(3);
    nee.estimator = Estimator::Nee;
    bsdf.estimator = Estimator::Bsdf;
    Blocks a = render_blocks(s, mis, 48, 64), b = render_blocks(s, nee, 48, 64),
           c = render_blocks(s, bsdf, 48, 256);
    expect_agree(a, b, "mis vs nee");
    expect_agree(a, c, "mis vs bsdf");
}

TEST(Estimators, MisNeeAndBsdfAgreeOnTheVeachScene) {
    Scene s = load_scene(std::string(TIDE_SCENE_DIR) + "/veach-mis.xml");
    IntegratorSettings mis = settings(18), nee = settings(19), bsdf = settings(20);
    nee.estimator = Estimator::Nee;
    bsdf.estimator = Estimator::Bsdf;
    Blocks a = render_blocks(s, mis, 48, 128);
    expect_agree(a, render_blocks(s, nee, 48, 128), "mis vs nee");
    // BRDF sampling alone finds the smaller lights (radius 0.3 to 0.033, radiance 15 to 2500)
    // so rarely on the diffuse backdrop that its per-block means are far from normal at any
    // test budget (a few samples carry most of the value): its standard errors would be
    // wrong, not its mean. It is compared with the largest light only.
    s.spheres.erase(std::remove_if(s.spheres.begin(), s.spheres.end(),
                                   [](const SceneSphere& sp) { return sp.radius < 0.5f; }),
                    s.spheres.end());
    expect_agree(render_blocks(s, mis, 48, 128), render_blocks(s, bsdf, 48, 512), "mis vs bsdf");
}

// Textured emitters (a checkerboard rectangle, a bitmap sphere: tests/mitsuba/scenes): the
// radiance a hit sees and the one next-event estimation samples must agree, or MIS and its
// parts part; so must spherical triangle sampling, which finds the uv from the point.
TEST(Estimators, MisNeeAndBsdfAgreeWithTexturedEmitters) {
    Scene s = load_scene(std::string(TIDE_REFERENCE_DIR) + "/../mitsuba/scenes/emit-texture.xml");
    IntegratorSettings mis = settings(23), nee = settings(24), bsdf = settings(25),
                       sph = settings(26), pick = settings(27);
    nee.estimator = Estimator::Nee;
    bsdf.estimator = Estimator::Bsdf;
    sph.spherical_triangles = true;
    pick.light_pick = LightPick::Contribution;
    Blocks a = render_blocks(s, mis, 48, 128);
    expect_agree(a, render_blocks(s, nee, 48, 128), "mis vs nee");
    expect_agree(a, render_blocks(s, bsdf, 48, 256), "mis vs bsdf");
    expect_agree(a, render_blocks(s, sph, 48, 128), "area vs spherical");
    expect_agree(a, render_blocks(s, pick, 48, 128), "power vs contribution pick");
}

// A scene with every light kind and shape: sphere lights, an emissive quad, a point light and
// a constant environment, over spheres and a floor of several models.
Scene mixed_lights_scene() {
    Scene s = make_gallery();
    s.spheres.push_back({glm::vec3(-3, 3, -2), 0.3f,
                         s.add_material(lambert("s1", glm::vec3(0), glm::vec3(20, 10, 5)))});
    s.spheres.push_back(
        {glm::vec3(3, 2, -3), 0.05f, s.add_material(lambert("s2", glm::vec3(0), glm::vec3(400)))});
    s.point_lights.push_back({glm::vec3(0, 3, -4), glm::vec3(6, 8, 10)});
    s.environment.present = true;
    s.environment.radiance = glm::vec3(0.1f, 0.15f, 0.2f);
    return s;
}

TEST(Estimators, MisAndNeeAgreeWithEveryLightKind) {
    Scene s = mixed_lights_scene();
    IntegratorSettings mis = settings(4), nee = settings(5);
    mis.light_pick = nee.light_pick = LightPick::Contribution;  // MIS with picks per point
    nee.estimator = Estimator::Nee;
    expect_agree(render_blocks(s, mis, 48, 64), render_blocks(s, nee, 48, 64), "mis vs nee");
}

// A sky map with a small bright sun (as scenes/env-lit.xml) over a floor and spheres.
Scene env_map_scene() {
    Scene s;
    SceneTexture sky;
    sky.width = 32;
    sky.height = 16;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) {
            float v = (x == 10 && y == 4) ? 200.0f : 0.2f + 0.05f * y;
            sky.rgb.insert(sky.rgb.end(), {v, 0.9f * v, 0.8f * v});
        }
    s.textures.push_back(sky);
    s.environment.present = true;
    s.environment.texture = 0;
    uint32_t floor = s.add_material(lambert("floor", glm::vec3(0.5f)));
    s.add_quad(glm::vec3(-5, 0, -5), glm::vec3(-5, 0, 5), glm::vec3(5, 0, 5), glm::vec3(5, 0, -5),
               floor);
    s.spheres.push_back({glm::vec3(-0.6f, 0.5f, 0), 0.5f,
                         s.add_material(phong("phong", glm::vec3(0.3f), glm::vec3(0.5f), 40.0f))});
    s.spheres.push_back({glm::vec3(0.6f, 0.5f, 0), 0.5f,
                         s.add_material(lambert("red", glm::vec3(0.7f, 0.2f, 0.2f)))});
    s.camera.position = glm::vec3(0, 1.5f, 4);
    s.camera.target = glm::vec3(0, 0.4f, 0);
    return s;
}

TEST(Estimators, MisNeeAndBsdfAgreeUnderAnEnvironmentMap) {
    Scene s = env_map_scene();
    IntegratorSettings mis = settings(13), nee = settings(14), bsdf = settings(15);
    nee.estimator = Estimator::Nee;
    bsdf.estimator = Estimator::Bsdf;
    Blocks a = render_blocks(s, mis, 48, 64);
    expect_agree(a, render_blocks(s, nee, 48, 64), "mis vs nee");
    expect_agree(a, render_blocks(s, bsdf, 48, 256), "mis vs bsdf");
}

// The map's sampling routine returns the density its pdf routine evaluates, and it picks
// texels with the frequencies of its distribution (chi-square).
TEST(EnvironmentMap, SampleDensityMatchesPdfAndTexelFrequencies) {
    Scene s = env_map_scene();
    s.environment.to_world = glm::mat4(glm::vec4(0, 0, 1, 0), glm::vec4(0, 1, 0, 0),
                                       glm::vec4(-1, 0, 0, 0), glm::vec4(0, 0, 0, 1));
    DeviceScene d = prepare_scene(s);
    const uint* ti = d.tex_info.data();
    const float* tp = d.tex_params.data();
    const float* tx = d.texels.data();
    const float* ed = d.env_dist.data();
    const uint32_t n = d.texture_count, w = 32, h = 16;
    std::vector<double> count(w * h, 0.0);
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const int draws = 400000;
    int mismatches = 0;
    for (int k = 0; k < draws; ++k) {
        float pdf = 0.0f;
        Vec3 dir = env_map_sample(ti, tp, tx, n, ed, d.lights, u(rng), u(rng), &pdf);
        ASSERT_NEAR(v_length2(dir), 1.0f, 1e-4f);
        float back = env_map_pdf(ti, tp, tx, n, ed, d.lights, dir);
        // The round trip through the direction may cross into the next texel at a boundary.
        mismatches += std::fabs(back - pdf) > 2e-3f * pdf + 1e-6f;
        uint32_t col = std::min<uint32_t>(w - 1, env_u(d.lights, dir) * w);
        uint32_t row = std::min<uint32_t>(h - 1, env_v(d.lights, dir) * h);
        count[row * w + col] += 1;
    }
    EXPECT_LT(mismatches, draws / 1000);
    double chi2 = 0.0;
    int dof = -1;
    for (uint32_t i = 0; i < w * h; ++i) {
        double e = draws * ed[h + w * h + i];
        if (e < 5) continue;  // tiny floor texels: too few draws for the test
        chi2 += (count[i] - e) * (count[i] - e) / e;
        ++dof;
    }
    EXPECT_GT(test::chi_square_p(chi2, dof), 0.01);
}

TEST(Estimators, LightPickStrategiesAgree) {
    Scene s = mixed_lights_scene();
    IntegratorSettings c = settings(6), p = settings(7), u = settings(8);
    c.light_pick = LightPick::Contribution;
    p.light_pick = LightPick::Power;
    u.light_pick = LightPick::Uniform;
    Blocks a = render_blocks(s, c, 48, 64);
    expect_agree(a, render_blocks(s, p, 48, 64), "contribution vs power");
    expect_agree(a, render_blocks(s, u, 48, 64), "contribution vs uniform");
}

TEST(Estimators, SphericalAndAreaTriangleSamplingAgree) {
    Scene s = make_cornell_box();
    IntegratorSettings area = settings(21), sph = settings(22);
    sph.spherical_triangles = true;
    expect_agree(render_blocks(s, area, 48, 64), render_blocks(s, sph, 48, 64),
                 "area vs spherical");
}

TEST(Estimators, CosineAndUniformHemisphereAgree) {
    Scene s = make_cornell_box();
    IntegratorSettings cos = settings(9), uni = settings(10);
    uni.uniform_hemisphere = true;
    expect_agree(render_blocks(s, cos, 48, 64), render_blocks(s, uni, 48, 64), "cosine vs uniform");
}

TEST(Estimators, RussianRouletteOnAndOffAgree) {
    Scene s = make_cornell_box();
    IntegratorSettings on = settings(11), off = settings(12);
    on.rr_depth = 1;
    off.rr_depth = UINT32_MAX;
    expect_agree(render_blocks(s, on, 48, 64), render_blocks(s, off, 48, 64), "rr on vs off");
}

TEST(Clamp, InfIsBitwiseTheUnclampedRender) {
    Scene s = make_cornell_box();
    RenderOptions o;
    o.width = o.height = 24;
    o.spp = 4;
    RenderResult a = render(s, test::device(), o);
    o.integrator.clamp = INFINITY;
    RenderResult b = render(s, test::device(), o);
    ASSERT_EQ(a.film.pixels.size(), b.film.pixels.size());
    EXPECT_TRUE(test::bitwise_equal(a.film, b.film));
    o.integrator.clamp = 0.5f;  // a real clamp removes energy and reports it
    RenderResult c = render(s, test::device(), o);
    EXPECT_GT(c.film.clamp_report().removed, 0.0);
    EXPECT_LT(c.film.summary().mean, a.film.summary().mean);
    EXPECT_EQ(a.film.clamp_report().removed, 0.0);
}

// Many lights (so light picking by contribution descends the light BVH): a grid of 12 x 12
// small emissive quads of varied colours and orientations over a floor, a sphere light and a
// point light.
Scene many_lights_scene() {
    Scene s;
    uint32_t floor = s.add_material(lambert("floor", glm::vec3(0.5f)));
    s.add_quad(glm::vec3(-6, 0, -6), glm::vec3(-6, 0, 6), glm::vec3(6, 0, 6), glm::vec3(6, 0, -6),
               floor);
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 12; ++j) {
            glm::vec3 c(-5.5f + i, 2.0f + 0.1f * ((i * 7 + j * 3) % 5), -5.5f + j);
            glm::vec3 le(1.0f + (i % 3), 1.0f + (j % 4), 2.0f + ((i + j) % 2));
            uint32_t m = s.add_material(lambert("l", glm::vec3(0), le * float(1 + (i * j) % 7)));
            float tilt = 0.3f * ((i + 2 * j) % 3 - 1);
            glm::vec3 u(0.15f, 0, 0), v(0, 0.15f * std::sin(tilt), 0.15f * std::cos(tilt));
            s.add_quad(c - u - v, c + u - v, c + u + v, c - u + v, m);  // facing down (-y)
        }
    s.spheres.push_back(
        {glm::vec3(2, 1, 1), 0.2f, s.add_material(lambert("sl", glm::vec3(0), glm::vec3(30)))});
    s.point_lights.push_back({glm::vec3(-2, 1.5f, -1), glm::vec3(5)});
    s.camera.position = glm::vec3(0, 1.2f, 7);
    s.camera.target = glm::vec3(0, 0.5f, 0);
    return s;
}

TEST(Estimators, LightBvhAndPowerPickingAgree) {
    Scene s = many_lights_scene();
    ASSERT_GT(prepare_scene(s).lights.count, kMaxContributionLights);
    IntegratorSettings c = settings(16), p = settings(17);
    c.light_pick = LightPick::Contribution;  // more than 64 lights: through the light BVH
    p.light_pick = LightPick::Power;
    expect_agree(render_blocks(s, c, 48, 64), render_blocks(s, p, 48, 64), "bvh vs power");
}

// The light BVH on the host (the kernels' header): picking frequencies match
// lbvh_pick_probability (chi-square), the probabilities sum to one, and no light that can
// light the shading point has probability zero.
TEST(LightPick, BvhFrequenciesMatchTheirProbabilityAndRuleOutNoLight) {
    DeviceScene d = prepare_scene(many_lights_scene());
    const float* nodes = d.light_bvh.nodes.data();
    const uint32_t nc = d.light_bvh.node_count, lc = d.lights.count;
    ASSERT_GT(nc, 1u);
    ASSERT_LE(d.light_bvh.depth, TIDE_LBVH_MAX_DEPTH);
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    double lost = 0.0;
    for (int point = 0; point < 10; ++point) {
        Vec3 x = vec3(10 * u(rng) - 5, 1.5f * u(rng), 10 * u(rng) - 5);
        Vec3 n = v_normalize(vec3(u(rng) - 0.5f, u(rng), u(rng) - 0.5f));
        std::vector<double> prob(lc, 0.0), observed(lc, 0.0);
        double total = 0.0;
        for (uint32_t l = 0; l < lc; ++l) {
            prob[l] = lbvh_pick_probability(nodes, nc, d.light_bvh.trail[l], x, n);
            total += prob[l];
            if (light_kind(d.light_table.data(), lc, l) != TIDE_LIGHT_TRIANGLE) continue;
            // A corner of the triangle above x's surface and x in front of it: it can light x.
            Vec3 v0 = soa_vec3(d.light_table.data(), lc, TIDE_LIGHT_P, l);
            Vec3 nl = soa_vec3(d.light_table.data(), lc, TIDE_LIGHT_N, l);
            bool can = false;
            for (uint32_t e : {0u, TIDE_LIGHT_E1, TIDE_LIGHT_E2}) {
                Vec3 y = e ? v_add(v0, soa_vec3(d.light_table.data(), lc, e, l)) : v0;
                can = can || (v_dot(n, v_sub(y, x)) > 1e-3f && v_dot(nl, v_sub(x, y)) > 1e-3f);
            }
            if (can) EXPECT_GT(prob[l], 0.0) << "light " << l << " was ruled out";
        }
        // The descent can end at a node whose children both have importance zero (the bounds
        // are not monotone: a node whose bounding sphere holds x counts every direction), so
        // the probabilities may sum to less than one; the rest is "no light", never a wrong one.
        ASSERT_LE(total, 1.0 + 1e-4);
        prob.push_back(std::max(0.0, 1.0 - total));
        observed.push_back(0.0);
        const int draws = 200000;
        for (int k = 0; k < draws; ++k) {
            float p = 0.0f;
            uint32_t l = lbvh_pick(nodes, nc, x, n, u(rng), &p);
            if (l == TIDE_NO_LIGHT) {
                ASSERT_EQ(p, 0.0f);
                observed[lc] += 1;
                continue;
            }
            ASSERT_LT(l, lc);
            ASSERT_NEAR(p, prob[l], 1e-4 * prob[l] + 1e-9);
            observed[l] += 1;
        }
        lost += prob[lc];
        double chi2 = 0.0, pool_e = 0.0, pool_o = 0.0;
        int dof = -1;
        for (uint32_t l = 0; l <= lc; ++l) {
            double e = prob[l] * draws;
            if (e < 5) {  // small expectations pooled into one bin
                pool_e += e;
                pool_o += observed[l];
                continue;
            }
            chi2 += (observed[l] - e) * (observed[l] - e) / e;
            ++dof;
        }
        if (pool_e >= 5) {
            chi2 += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
            ++dof;
        }
        EXPECT_GT(test::chi_square_p(chi2, dof), 0.01 / 10) << "point " << point;
    }
    std::printf("light BVH: %.1f%% of picks end without a light (mean over the points)\n",
                10.0 * lost);
}

// Light picking by contribution, on the host (the same header the kernels use): at random
// shading points, the probability pick_probability() weights a sample with matches the
// frequency with which light_pick_weighted() picks that light.
TEST(LightPick, ContributionFrequenciesMatchTheirProbability) {
    DeviceScene d = prepare_scene(mixed_lights_scene());
    const uint32_t lc = d.lights.count;
    ASSERT_GE(lc, 5u);
    ASSERT_LE(lc, TIDE_MAX_CONTRIBUTION_LIGHTS);  // the weights array
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    int tested = 0;
    for (int point = 0; point < 20; ++point) {
        Vec3 x = vec3(8 * u(rng) - 4, 3 * u(rng), 6 * u(rng) - 4);
        Vec3 n = v_normalize(vec3(u(rng) - 0.5f, u(rng), u(rng) - 0.5f));
        float weights[TIDE_MAX_CONTRIBUTION_LIGHTS];
        float sum = light_weights(d.light_table.data(), lc, x, n, weights);
        if (!(sum > 0.0f)) continue;
        const int draws = 20000;
        std::vector<double> observed(lc, 0.0);
        for (int k = 0; k < draws; ++k) {
            float w = 0.0f;
            uint32_t l = light_pick_weighted(weights, lc, sum, u(rng), &w);
            ASSERT_EQ(w, light_weight(d.light_table.data(), lc, l, x, n));
            observed[l] += 1;
        }
        double chi2 = 0.0, total_p = 0.0;
        int dof = -1;
        for (uint32_t l = 0; l < lc; ++l) {
            double p = light_weight(d.light_table.data(), lc, l, x, n) / sum;
            total_p += p;
            if (p == 0.0) {
                EXPECT_EQ(observed[l], 0.0) << "a light of probability 0 was picked";
                continue;
            }
            double e = p * draws;
            chi2 += (observed[l] - e) * (observed[l] - e) / e;
            ++dof;
        }
        EXPECT_NEAR(total_p, 1.0, 1e-5);
        EXPECT_GT(test::chi_square_p(chi2, dof), 0.01 / 20) << "point " << point;  // Bonferroni
        ++tested;
    }
    EXPECT_GE(tested, 15);
}
}  // namespace
}  // namespace tide
