#include "throughput/rays.h"

#include <cmath>
#include <random>

#include "error.h"
#include "kernels/shared/sampling.h"
#include "throughput/native.h"

namespace tide::bench {
namespace {
constexpr int kTile = 8;  // primary rays: 8 x 8 pixel tiles

// Camera rays as kernels/generate.cl makes them: jittered in the pixel (box filter), starting
// on the near clip plane and ending on the far one.
RayBatch primary_rays(const Scene& scene, size_t rays, std::mt19937& rng) {
    int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(rays))));
    side = (side + kTile - 1) / kTile * kTile;
    Camera cam = make_camera(scene.camera, side, side);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    RayBatch b;
    b.name = "primary";
    b.camera = true;
    Vec3 fwd = vec3(cam.fwd_x, cam.fwd_y, cam.fwd_z);
    Vec3 right = vec3(cam.right_x, cam.right_y, cam.right_z);
    Vec3 up = vec3(cam.up_x, cam.up_y, cam.up_z);
    Vec3 pos = vec3(cam.pos_x, cam.pos_y, cam.pos_z);
    for (int ty = 0; ty < side; ty += kTile)
        for (int tx = 0; tx < side; tx += kTile)
            for (int y = ty; y < ty + kTile; ++y)
                for (int x = tx; x < tx + kTile; ++x) {
                    if (b.size() == rays) return b;
                    float s = (static_cast<float>(x) + u(rng)) / static_cast<float>(side);
                    float t = (static_cast<float>(y) + u(rng)) / static_cast<float>(side);
                    Vec3 d = v_add(fwd, v_scale(right, 2.0f * s - 1.0f));
                    d = v_normalize(v_add(d, v_scale(up, 1.0f - 2.0f * t)));
                    float inv_cos = 1.0f / v_dot(d, fwd);
                    Vec3 o = v_add(pos, v_scale(d, cam.near_clip * inv_cos));
                    b.push(o, d, (cam.far_clip - cam.near_clip) * inv_cos);
                }
    return b;
}

struct SurfacePoint {
    Vec3 p, n;  // n: unit geometric normal on the side the camera ray came from
};

// The primary hits in pixel order (row by row), whatever the tile order of the rays.
std::vector<SurfacePoint> primary_hits(const RayBatch& primary, const Bvh& bvh, int threads) {
    std::vector<uint32_t> no_info(bvh.tris.size(), 0u);
    Hits hits;
    NativeTracer(bvh, no_info, threads).trace(primary, hits);
    size_t side = static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(primary.size()))));
    side = (side + kTile - 1) / kTile * kTile;
    const size_t tiles_x = side / kTile;
    std::vector<SurfacePoint> pts;
    for (size_t y = 0; y < side; ++y)
        for (size_t x = 0; x < side; ++x) {
            size_t tile = (y / kTile) * tiles_x + x / kTile;
            size_t i = tile * kTile * kTile + (y % kTile) * kTile + x % kTile;
            if (i >= primary.size() || hits.prim[i] == TIDE_NO_HIT) continue;
            Vec3 n = vec3(hits.nx[i], hits.ny[i], hits.nz[i]);
            Vec3 d = vec3(primary.dx[i], primary.dy[i], primary.dz[i]);
            if (v_dot(n, d) > 0.0f) n = v_neg(n);
            pts.push_back({vec3(hits.px[i], hits.py[i], hits.pz[i]), n});
        }
    return pts;
}

RayBatch diffuse_rays(const std::vector<SurfacePoint>& pts, size_t rays, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    RayBatch b;
    b.name = "diffuse";
    for (size_t i = 0; b.size() < rays; i = (i + 1) % pts.size()) {
        Frame f = frame_from_normal(pts[i].n);
        Vec3 d = frame_to_world(f, sample_cosine_hemisphere(u(rng), u(rng)));
        b.push(offset_ray_origin(pts[i].p, pts[i].n), d, TIDE_INF);
    }
    return b;
}

RayBatch shadow_rays(const Scene& scene, const std::vector<SurfacePoint>& pts, size_t rays,
                     std::mt19937& rng) {
    std::vector<Triangle> lights;
    for (size_t i = 0; i < scene.triangles.size(); ++i) {
        glm::vec3 e = scene.materials[scene.material_of[i]].emission;
        if (e.x + e.y + e.z > 0.0f) lights.push_back(scene.triangles[i]);
    }
    if (lights.empty()) throw Error("bench scene " + scene.name + " has no emissive triangle");
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::uniform_int_distribution<size_t> pick(0, lights.size() - 1);
    RayBatch b;
    b.name = "shadow";
    b.any_hit = true;
    for (size_t i = 0; b.size() < rays; i = (i + 1) % pts.size()) {
        const Triangle& l = lights[pick(rng)];
        Bary w = sample_triangle_uniform(u(rng), u(rng));
        Vec3 y = tri_point(l, w.b1, w.b2);
        Vec3 o = offset_ray_origin(pts[i].p, pts[i].n);
        Vec3 ny = v_normalize(tri_normal(l));
        if (v_dot(ny, v_sub(o, y)) < 0.0f) ny = v_neg(ny);  // the light's side facing the origin
        Vec3 target = offset_ray_origin(y, ny);
        b.push(o, v_sub(target, o), 1.0f);
    }
    return b;
}
}  // namespace

void RayBatch::push(Vec3 o, Vec3 d, float t) {
    ox.push_back(o.x);
    oy.push_back(o.y);
    oz.push_back(o.z);
    dx.push_back(d.x);
    dy.push_back(d.y);
    dz.push_back(d.z);
    tmax.push_back(t);
}

std::vector<RayBatch> make_ray_batches(const Scene& scene, const Bvh& bvh, size_t rays,
                                       int threads) {
    if (rays == 0) throw Error("a ray batch needs at least one ray");
    std::mt19937 rng(20261215u);
    std::vector<RayBatch> batches;
    batches.push_back(primary_rays(scene, rays, rng));
    std::vector<SurfacePoint> pts = primary_hits(batches[0], bvh, threads);
    if (pts.empty()) throw Error("no camera ray hits bench scene " + scene.name);
    batches.push_back(diffuse_rays(pts, rays, rng));
    batches.push_back(shadow_rays(scene, pts, rays, rng));
    return batches;
}
}  // namespace tide::bench
