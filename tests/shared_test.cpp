// Unit tests of kernels/shared/ compiled as C++: the same functions the kernels call.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "kernels/shared/geometry.h"
#include "kernels/shared/rng.h"
#include "kernels/shared/lights.h"
#include "kernels/shared/sampling.h"
#include "kernels/shared/sphere.h"

namespace tide {
namespace {
TEST(Frame, OrthonormalForAnyNormalIncludingPoles) {
    std::mt19937 rng(1);
    std::normal_distribution<float> g;
    std::vector<Vec3> normals = {vec3(0, 0, 1), vec3(0, 0, -1), vec3(1, 0, -0.0f), vec3(1, 0, 0),
                                 vec3(0, 1, -0.0f)};
    for (int i = 0; i < 1000; ++i) normals.push_back(v_normalize(vec3(g(rng), g(rng), g(rng))));
    for (Vec3 n : normals) {
        n = v_scale(n, 1.0f / std::sqrt(v_length2(n)));
        Frame f = frame_from_normal(n);
        EXPECT_NEAR(v_length2(f.t), 1.0f, 1e-5f);
        EXPECT_NEAR(v_length2(f.b), 1.0f, 1e-5f);
        EXPECT_NEAR(v_dot(f.t, f.b), 0.0f, 1e-5f);
        EXPECT_NEAR(v_dot(f.t, n), 0.0f, 1e-5f);
        EXPECT_NEAR(v_dot(f.b, n), 0.0f, 1e-5f);
    }
}

// Rays aimed exactly at the shared edge (and vertex) of a fan of triangles hit at least one.
TEST(Watertight, SharedEdgesAreNeverMissed) {
    std::vector<Triangle> fan;
    const int k = 7;
    for (int i = 0; i < k; ++i) {
        float a0 = 2.0f * TIDE_PI * i / k, a1 = 2.0f * TIDE_PI * (i + 1) / k;
        fan.push_back({0, 0, 0, std::cos(a0), std::sin(a0), 0, std::cos(a1), std::sin(a1), 0});
    }
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 20000; ++i) {
        const Triangle& t = fan[i % k];
        float s = u(rng);  // a point on the edge v0-v1 (shared with the previous triangle)
        Vec3 target = v_add(tri_v0(t), v_scale(v_sub(tri_v1(t), tri_v0(t)), s));
        Vec3 org = vec3(u(rng) - 0.5f, u(rng) - 0.5f, 1.0f + u(rng));
        Vec3 dir = v_sub(target, org);
        WatertightRay r = watertight_setup(org, dir);
        int hits = 0;
        for (const Triangle& f : fan) hits += watertight_intersect(r, f, 2.0f).t > 0.0f;
        ASSERT_GE(hits, 1) << "ray " << i;
    }
}

TEST(Watertight, DegenerateTrianglesAreNeverHit) {
    Triangle line = {0, 0, 0, 1, 0, 0, 2, 0, 0};
    WatertightRay r = watertight_setup(vec3(1, 0, 1), vec3(0, 0, -1));
    EXPECT_LT(watertight_intersect(r, line, 10.0f).t, 0.0f);
}

// The offset origin lies strictly on the side the normal points to, at any magnitude.
TEST(OffsetRayOrigin, LeavesTheSurfaceAtAnyScale) {
    for (float scale : {1e-3f, 1.0f, 1e3f, 1e6f}) {
        Triangle t = {scale, 0, 0, 0, scale, 0, 0, 0, scale};
        Vec3 n = v_normalize(tri_normal(t));
        Vec3 p = tri_point(t, 0.3f, 0.3f);
        Vec3 o = offset_ray_origin(p, n);
        WatertightRay r = watertight_setup(o, v_neg(n));
        EXPECT_GT(watertight_intersect(r, t, TIDE_INF).t, 0.0f) << "scale " << scale;
        WatertightRay back = watertight_setup(o, n);
        EXPECT_LT(watertight_intersect(back, t, TIDE_INF).t, 0.0f) << "scale " << scale;
    }
}

TEST(Rng, DistinctKeysGiveDistinctValuesInUnitInterval) {
    std::set<uint32_t> seen;
    for (uint32_t px = 0; px < 64; ++px)
        for (uint32_t s = 0; s < 64; ++s) {
            Rand4 r = rand4(0, px, s, 0, TIDE_RNG_BSDF);
            for (float v : {r.a, r.b, r.c, r.d}) {
                ASSERT_GE(v, 0.0f);
                ASSERT_LT(v, 1.0f);
            }
            seen.insert(pcg4d(Uint4{px, s, 0, TIDE_RNG_BSDF}).x);
        }
    EXPECT_GT(seen.size(), 4090u);  // 4096 keys; a few 32-bit collisions in one lane are fine
}

TEST(Sampling, CosineHemisphereIsUnitAndUpper) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    double mean_z = 0.0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        Vec3 w = sample_cosine_hemisphere(u(rng), u(rng));
        ASSERT_NEAR(v_length2(w), 1.0f, 1e-4f);
        ASSERT_GE(w.z, 0.0f);
        mean_z += w.z / n;
    }
    // E[cos] under the cosine density is 2/3; its standard deviation is sqrt(1/2 - 4/9) / sqrt(n).
    EXPECT_NEAR(mean_z, 2.0 / 3.0, 4.0 * std::sqrt(0.5 - 4.0 / 9.0) / std::sqrt(n));
}
// Ray-sphere distances against double precision, for small spheres far away and large ones
// near; rays leaving the surface (origin offset outwards) never hit it again.
TEST(Sphere, IntersectionIsAccurateAndNeverSelfHits) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const float cases[][2] = {{1e-3f, 1e3f}, {1.0f, 3.0f}, {1e4f, 3e4f}};
    for (const auto& c : cases) {
        const float r = c[0], dist = c[1];
        int checked = 0;
        for (int i = 0; i < 2000; ++i) {
            Vec3 centre = vec3(u(rng) * dist, u(rng) * dist, u(rng) * dist);
            if (v_length2(centre) < 4.0f * r * r) continue;  // the origin must be outside
            Vec3 target = v_add(centre, v_scale(vec3(u(rng), u(rng), u(rng)), 0.7f * r));
            Vec3 o = vec3(0.0f, 0.0f, 0.0f);
            Vec3 d = v_normalize(v_sub(target, o));
            float t = sphere_intersect(centre, r, o, d, TIDE_INF);
            // Double-precision reference (d is unit only to float precision).
            double fx = -centre.x, fy = -centre.y, fz = -centre.z;
            double a = double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z;
            double b = fx * d.x + fy * d.y + fz * d.z;
            double cc = fx * fx + fy * fy + fz * fz - double(r) * r;
            double disc = b * b - a * cc;
            if (disc <= 0.36 * a * r * r) continue;  // within 0.8 r of the centre: a clear hit
            double t_ref = (-b - std::sqrt(disc)) / a;
            ASSERT_GT(t, 0.0f);
            // A few ulps of t: the float coordinates allow no better for tiny spheres far away.
            EXPECT_NEAR(t, t_ref, 1e-5 * r + 1e-6 * t_ref) << "r " << r << " dist " << dist;
            Vec3 p = sphere_point(centre, r, v_add(o, v_scale(d, t)));
            Vec3 n = v_normalize(v_sub(p, centre));
            Vec3 out = offset_ray_origin(p, n);
            Vec3 w = direction_around(n, 0.75f, 0.5f, 6.283f * (u(rng) * 0.5f + 0.5f));
            EXPECT_LT(sphere_intersect(centre, r, out, w, TIDE_INF), 0.0f);
            // Into the sphere, the far side is hit; only where the offset (a few hundred ulps
            // of the coordinates) is smaller than the sphere.
            Vec3 in = offset_ray_origin(p, v_neg(n));
            if (r >= 1.0f) EXPECT_GT(sphere_intersect(centre, r, in, v_neg(n), TIDE_INF), 1.9f * r);
            ++checked;
        }
        EXPECT_GT(checked, 500);
    }
}

// Cone sampling: every point sampled from outside is visible from the viewpoint, and the
// cosine to the axis is uniform on [cos theta_max, 1] (mean (1 + cos theta_max) / 2).
TEST(Sphere, ConeSamplingCoversTheVisibleCapUniformly) {
    const Vec3 c = vec3(0.0f, 0.0f, 0.0f), x = vec3(0.0f, 0.0f, 4.0f);
    const float r = 1.0f, cos_max = std::sqrt(1.0f - 1.0f / 16.0f);
    const int n = 200000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        float u1 = (i + 0.5f) / n, u2 = std::fmod(i * 0.618034f, 1.0f);
        Vec3 nrm = sphere_sample_normal(c, r, x, u1, u2);
        Vec3 y = v_add(c, v_scale(nrm, r));
        Vec3 w = v_normalize(v_sub(y, x));
        ASSERT_LE(v_dot(w, nrm), 1e-5f) << "sampled a point on the far side";
        sum += -w.z;  // cosine to the axis from x towards c
    }
    EXPECT_NEAR(sum / n, 0.5 * (1.0 + cos_max), 1e-4);
    EXPECT_NEAR(1.0 / sphere_pdf(c, r, x, 0.0f, 0.0f), 2.0 * M_PI * (1.0 - cos_max), 1e-5);
}
// Arvo's spherical triangle sampling: every direction meets the triangle, and the fraction
// landing in one part of it is that part's share of the solid angle.
TEST(SphericalTriangle, DirectionsAreUniformOverTheSolidAngle) {
    const Vec3 x = vec3(0.1f, -0.2f, 0.0f);
    const Vec3 v0 = vec3(-1.0f, -0.5f, 2.0f), v1 = vec3(1.5f, -0.2f, 1.0f),
               v2 = vec3(0.0f, 1.2f, 3.0f);
    const Vec3 mid = v_scale(v_add(v1, v2), 0.5f);  // splits the triangle into (v0 v1 m), (v0 m v2)
    float omega = triangle_solid_angle(x, v0, v_sub(v1, v0), v_sub(v2, v0));
    float omega1 = triangle_solid_angle(x, v0, v_sub(v1, v0), v_sub(mid, v0));
    Vec3 a = v_normalize(v_sub(v0, x)), b = v_normalize(v_sub(v1, x)),
         c = v_normalize(v_sub(v2, x));
    Triangle tri = {v0.x, v0.y, v0.z, v1.x, v1.y, v1.z, v2.x, v2.y, v2.z};
    Triangle half = {v0.x, v0.y, v0.z, v1.x, v1.y, v1.z, mid.x, mid.y, mid.z};
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const int n = 100000;
    int in_half = 0, misses = 0;
    for (int i = 0; i < n; ++i) {
        Vec3 w = sample_spherical_triangle(a, b, c, u(rng), u(rng));
        ASSERT_NEAR(v_length2(w), 1.0f, 1e-4f);
        WatertightRay r = watertight_setup(x, w);
        misses += watertight_intersect(r, tri, TIDE_INF).t <= 0.0f;  // only grazing the edges
        in_half += watertight_intersect(r, half, TIDE_INF).t > 0.0f;
    }
    EXPECT_LT(misses, n / 1000);  // float rounding at the edges; the light point is on the plane
    double p = omega1 / omega, se = std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(double(in_half) / n, p, 4.0 * se);
}
}  // namespace
}  // namespace tide
