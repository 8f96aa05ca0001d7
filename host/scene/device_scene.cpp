#include "scene/device_scene.h"

#include <chrono>

#include "error.h"

namespace tide {
std::string DeviceScene::build_options() const {
    uint32_t pow2 = 1;
    while (pow2 < lights.count) pow2 <<= 1;
    return "-DTIDE_LIGHT_POW2=" + std::to_string(pow2) + "u";
}

DeviceScene prepare_scene(const Scene& scene) {
    if (scene.triangles.empty()) throw Error("scene '" + scene.name + "' has no triangles");
    if (scene.material_of.size() != scene.triangles.size())
        throw Error("scene '" + scene.name + "': material list does not match the triangles");
    DeviceScene d;
    for (const SceneMaterial& m : scene.materials) {
        Material g{};
        g.type = m.type;
        g.albedo_r = m.albedo.r;
        g.albedo_g = m.albedo.g;
        g.albedo_b = m.albedo.b;
        g.emit_r = m.emission.r;
        g.emit_g = m.emission.g;
        g.emit_b = m.emission.b;
        d.materials.push_back(g);
    }
    auto t0 = std::chrono::steady_clock::now();
    d.bvh = build_bvh(scene.triangles);
    d.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    double area = 0.0;
    std::vector<double> cum;
    for (uint32_t i = 0; i < d.bvh.order.size(); ++i) {
        uint32_t mi = scene.material_of[d.bvh.order[i]];
        if (mi >= scene.materials.size())
            throw Error("scene '" + scene.name + "': triangle with material index " +
                        std::to_string(mi) + " of " + std::to_string(scene.materials.size()));
        d.tri_material.push_back(mi);
        const SceneMaterial& m = scene.materials[mi];
        if (glm::max(m.emission.r, glm::max(m.emission.g, m.emission.b)) <= 0.0f) continue;
        const Triangle& t = d.bvh.tris[i];
        double a = 0.5 * glm::length(glm::dvec3(glm::cross(
                             glm::vec3(t.v1x - t.v0x, t.v1y - t.v0y, t.v1z - t.v0z),
                             glm::vec3(t.v2x - t.v0x, t.v2y - t.v0y, t.v2z - t.v0z))));
        if (a <= 0.0) continue;  // degenerate emitters are never hit nor sampled
        area += a;
        cum.push_back(area);
        d.light_prim.push_back(i);
    }
    for (double c : cum) d.light_cdf.push_back(static_cast<float>(c / area));
    if (!d.light_cdf.empty()) d.light_cdf.back() = 1.0f;
    d.lights.count = static_cast<uint32_t>(d.light_prim.size());
    d.lights.inv_area = area > 0.0 ? static_cast<float>(1.0 / area) : 0.0f;
    return d;
}

namespace {
template <typename T>
cl::Buffer make_buffer(const cl::Context& ctx, const std::vector<T>& v) {
    // A zero-sized buffer is invalid in OpenCL; empty tables get one element that is never read.
    std::vector<T> copy = v.empty() ? std::vector<T>(1) : v;
    return cl::Buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, copy.size() * sizeof(T),
                      copy.data());
}
}  // namespace

SceneBuffers upload_scene(const cl::Context& context, const DeviceScene& s) {
    SceneBuffers b;
    b.nodes = make_buffer(context, s.bvh.nodes);
    b.tris = make_buffer(context, s.bvh.tris);
    b.tri_material = make_buffer(context, s.tri_material);
    b.materials = make_buffer(context, s.materials);
    b.light_prim = make_buffer(context, s.light_prim);
    b.light_cdf = make_buffer(context, s.light_cdf);
    return b;
}
}  // namespace tide
