// Whole renders with analytic answers for the lights and primitives beyond emissive
// triangles: analytic spheres, a constant environment, point lights, sphere lights, textures
// and shading normals. Each pixel whose footprint lies on one surface is compared with the
// exact radiance there: a Z-test against the render's standard error at family-wise
// significance 0.01 (Sidak, never looser than 3 s.e.), plus a small tolerance for the
// variation of the exact value across the pixel (box filter).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>

#include "render/render.h"
#include "scene/materials.h"
#include "test_util.h"

namespace tide {
namespace {
using glm::dvec3;
using glm::vec3;

using test::Exact;
using test::Ray;

float hit_sphere(const Ray& r, vec3 c, float rad) {
    vec3 f = r.o - c;
    float b = glm::dot(f, r.d), cc = glm::dot(f, f) - rad * rad, disc = b * b - cc;
    if (disc < 0) return -1;
    float t0 = -b - std::sqrt(disc), t1 = -b + std::sqrt(disc);
    return t0 > 0 ? t0 : (t1 > 0 ? t1 : -1);
}
float hit_plane_z0(const Ray& r) {
    return r.d.z != 0 ? -r.o.z / r.d.z : -1;
}

// Renders and compares every pixel whose five probes all have a known exact value; the
// expectation is their mean, the tolerance `rel` of it plus their spread.
void expect_exact(const Scene& s, int w, int h, uint32_t spp, uint32_t max_depth,
                  const Exact& exact, double rel = 1e-3, size_t min_pixels = 50,
                  Estimator estimator = Estimator::Mis) {
    RenderOptions o;
    o.integrator.estimator = estimator;
    o.width = w;
    o.height = h;
    o.spp = spp;
    o.integrator.max_depth = max_depth;
    o.integrator.seed = 7;
    RenderResult r = render(s, test::device(), o);
    ASSERT_EQ(r.nan_dropped, 0u);
    test::expect_exact_pixels(s, r.film, exact, rel, min_pixels);
}

Scene env_scene(vec3 radiance) {
    Scene s;
    s.environment.present = true;
    s.environment.radiance = radiance;
    s.camera.position = vec3(0, 0, 4);
    s.camera.target = vec3(0);
    s.camera.vfov_deg = 40;
    return s;
}

// Radiance seen by a probe ray of the env scene with one sphere: `on_sphere` where it hits,
// the environment where it misses.
Exact sphere_in_env(vec3 env, dvec3 on_sphere) {
    return [=](const Ray& r) -> std::optional<dvec3> {
        return hit_sphere(r, vec3(0), 1.0f) > 0 ? on_sphere : dvec3(env);
    };
}

TEST(Environment, LambertSphereReflectsAlbedoTimesRadiance) {
    const vec3 env(0.5f, 1.0f, 2.0f);
    Scene s = env_scene(env);
    s.spheres.push_back({vec3(0), 1.0f, s.add_material(lambert("grey", vec3(0.6f)))});
    expect_exact(s, 32, 32, 64, 16, sphere_in_env(env, 0.6 * dvec3(env)));
}

// An environment map of one value everywhere is a constant environment: the importance
// sampling of the map must integrate to one, whichever estimator finds the light.
TEST(Environment, UniformMapLightsLikeAConstant) {
    const float level = 0.7f;
    for (Estimator e : {Estimator::Mis, Estimator::Nee, Estimator::Bsdf}) {
        SCOPED_TRACE(static_cast<int>(e));
        Scene s = env_scene(vec3(0.0f));
        SceneTexture map;
        map.width = 8;
        map.height = 4;
        map.rgb.assign(8 * 4 * 3, level);
        s.textures.push_back(map);
        s.environment.texture = 0;
        s.environment.to_world = glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(1, 2, 3));
        s.spheres.push_back({vec3(0), 1.0f, s.add_material(lambert("grey", vec3(0.6f)))});
        expect_exact(s, 24, 24, 64, 16, sphere_in_env(vec3(level), dvec3(0.6 * level)), 1e-3, 50,
                     e);
    }
}

// Lossless objects in a uniform environment are invisible.
TEST(Environment, MirrorAndGlassSpheresAreInvisible) {
    const vec3 env(0.5f, 1.0f, 2.0f);
    for (SceneMaterial m : {mirror("mirror"), dielectric("glass", 1.5f)}) {
        SCOPED_TRACE(m.name);
        Scene s = env_scene(env);
        s.spheres.push_back({vec3(0), 1.0f, s.add_material(m)});
        expect_exact(s, 32, 32, 64, 64, sphere_in_env(env, dvec3(env)));
    }
}

// A Lambertian floor z = 0 (20 x 20, albedo a) seen from above.
Scene floor_scene(float albedo, const TriangleShading* sh = nullptr) {
    Scene s;
    uint32_t m = s.add_material(lambert("floor", vec3(albedo)));
    vec3 a(-10, -10, 0), b(10, -10, 0), c(10, 10, 0), d(-10, 10, 0);
    TriangleShading s0, s1;
    if (sh) s0 = s1 = *sh;
    s0.uv[0] = {0, 0}, s0.uv[1] = {1, 0}, s0.uv[2] = {1, 1};
    s1.uv[0] = {0, 0}, s1.uv[1] = {1, 1}, s1.uv[2] = {0, 1};
    s.add_triangle(a, b, c, m, s0);
    s.add_triangle(a, c, d, m, s1);
    s.camera.position = vec3(0, 0, 3);
    s.camera.target = vec3(0);
    s.camera.vfov_deg = 60;
    return s;
}

// Direct light from a point light of intensity I at height h: a / pi x I cos / d^2.
TEST(PointLight, LambertFloorMatchesInverseSquareLaw) {
    const float a = 0.5f;
    const vec3 I(1, 2, 3), pos(0.3f, -0.2f, 1.0f);
    Scene s = floor_scene(a);
    s.point_lights.push_back({pos, I});
    expect_exact(s, 32, 32, 16, 2, [&](const Ray& r) -> std::optional<dvec3> {
        float t = hit_plane_z0(r);
        if (t <= 0) return std::nullopt;
        vec3 p = r.o + t * r.d, d = pos - p;
        double d2 = glm::dot(d, d), cos = pos.z / std::sqrt(d2);
        return a / M_PI * dvec3(I) * cos / d2;
    });
}

// A sphere light (radius r, radiance Le, centre at height h) over a Lambertian floor: the
// irradiance of a spherical cap above the horizon is pi Le sin^2(theta_max) cos(alpha), so the
// floor's radiance is a Le r^2 h / D^3 at distance D from the centre. Exercises cone sampling
// and the MIS weight of BRDF-sampled rays that hit the sphere.
TEST(SphereLight, LambertFloorMatchesTheSphericalCapIrradiance) {
    const float a = 0.5f, rad = 0.25f;
    const vec3 le(4.0f, 2.0f, 1.0f), c(0.2f, 0.1f, 1.0f);
    Scene s = floor_scene(a);
    s.spheres.push_back({c, rad, s.add_material(lambert("light", vec3(0), le))});
    s.camera.position = vec3(0, -2.5f, 2.0f);
    expect_exact(s, 32, 32, 64, 2, [&](const Ray& r) -> std::optional<dvec3> {
        if (hit_sphere(r, c, rad) > 0) return dvec3(le);  // seen directly
        float t = hit_plane_z0(r);
        if (t <= 0) return std::nullopt;
        vec3 p = r.o + t * r.d;
        double D = glm::length(c - p);
        return double(a) * dvec3(le) * double(rad * rad) * double(c.z) / (D * D * D);
    });
}

// Textures on the floor under a white environment: radiance = albedo(uv). The floor's uv runs
// over [0, 1]^2 from (-10, -10) to (10, 10); the camera sees the middle, scaled up by to_uv.
void expect_textured_floor(SceneTexture tex, const std::function<vec3(float, float)>& colour) {
    Scene s = floor_scene(1.0f);
    s.environment.present = true;
    s.environment.radiance = vec3(1.0f);
    tex.to_uv = glm::mat3(glm::vec3(8, 0, 0), glm::vec3(0, 8, 0), glm::vec3(0.3f, 0.1f, 1));
    s.textures.push_back(tex);
    s.materials[0].albedo_tex = 0;
    s.camera.vfov_deg = 40;
    expect_exact(s, 48, 48, 32, 4, [&](const Ray& r) -> std::optional<dvec3> {
        vec3 p = r.o + hit_plane_z0(r) * r.d;
        float u = (p.x + 10) / 20 * 8 + 0.3f, v = (p.y + 10) / 20 * 8 + 0.1f;
        return dvec3(colour(u, v));
    });
}

TEST(Textures, CheckerboardOnAFloor) {
    SceneTexture t;
    t.kind = SceneTexture::Checkerboard;
    t.color0 = vec3(0.8f, 0.2f, 0.2f);
    t.color1 = vec3(0.1f, 0.1f, 0.6f);
    expect_textured_floor(t, [&](float u, float v) {
        float fu = u - std::floor(u), fv = v - std::floor(v);
        return (fu > 0.5f) == (fv > 0.5f) ? t.color0 : t.color1;
    });
}

TEST(Textures, NearestBitmapOnAFloor) {
    SceneTexture t;
    t.kind = SceneTexture::Bitmap;
    t.width = 2;
    t.height = 2;
    t.nearest = true;
    t.rgb = {0.9f, 0.1f, 0.1f, 0.1f, 0.9f, 0.1f, 0.1f, 0.1f, 0.9f, 0.5f, 0.5f, 0.5f};
    expect_textured_floor(t, [&](float u, float v) {
        int x = static_cast<int>(std::floor((u - std::floor(u)) * 2));
        int y = static_cast<int>(std::floor((v - std::floor(v)) * 2));  // row 0 is v in [0, 1/2)
        const float* p = &t.rgb[3 * (2 * y + x)];
        return vec3(p[0], p[1], p[2]);
    });
}

// Shading normals under a white environment, albedo a (kernels/shared/shade_common.h has the
// rule). Vertex normals tilted by beta from the geometric normal:
//  - towards the viewer: the shading frame is used and directions below the geometric surface
//    are cut, leaving the isotropic-sky view factor: a (1 + cos beta) / 2;
//  - away from the viewer, so it sees the back of the shading normal: the geometric normal
//    is used for that hit, radiance a (no black fringes).
TEST(ShadingNormals, TiltedNormalsFollowTheDocumentedRule) {
    const float a = 0.5f, beta = 1.2f;  // about 69 degrees
    for (float side : {-1.0f, 1.0f}) {
        SCOPED_TRACE(side < 0 ? "towards the viewer" : "away from the viewer");
        TriangleShading sh;
        for (glm::vec3& n : sh.n) n = vec3(0, side * std::sin(beta), std::cos(beta));
        Scene s = floor_scene(a, &sh);
        s.environment.present = true;
        s.environment.radiance = vec3(1.0f);
        s.camera.position = vec3(0, -3, 1.2f);  // wo has a negative y component
        double expected = side < 0 ? a * (1 + std::cos(beta)) / 2 : a;
        expect_exact(s, 32, 32, 64, 2, [&](const Ray& r) -> std::optional<dvec3> {
            vec3 p = r.o + hit_plane_z0(r) * r.d;
            if (hit_plane_z0(r) <= 0 || std::fabs(p.x) > 9.5f || std::fabs(p.y) > 9.5f)
                return std::nullopt;  // beyond the floor
            return dvec3(expected);
        });
    }
}
}  // namespace
}  // namespace tide
