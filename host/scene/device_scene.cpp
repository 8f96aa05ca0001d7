#include "scene/device_scene.h"

#include <algorithm>
#include <array>
#include <chrono>

#include "error.h"

namespace tide {
std::string DeviceScene::build_options() const {
    uint32_t pow2 = 1;
    while (pow2 < lights.count) pow2 <<= 1;
    return "-DTIDE_LIGHT_POW2=" + std::to_string(pow2) +
           "u -DTIDE_MISS_TYPE=" + std::to_string(brdf_types.front()) + "u" +
           (gaussian_filter ? " -DTIDE_FILTER_GAUSSIAN" : "");
}

DeviceScene prepare_scene(const Scene& scene) {
    if (scene.triangles.empty()) throw Error("scene '" + scene.name + "' has no triangles");
    if (scene.material_of.size() != scene.triangles.size())
        throw Error("scene '" + scene.name + "': material list does not match the triangles");
    DeviceScene d;
    d.gaussian_filter = scene.camera.filter_stddev > 0.0f;
    d.material_count = static_cast<uint32_t>(scene.materials.size());
    d.materials.assign(TIDE_MAT_FIELDS * d.material_count, 0.0f);
    for (uint32_t i = 0; i < d.material_count; ++i) {
        const SceneMaterial& m = scene.materials[i];
        if (m.type >= TIDE_BRDF_TYPES)
            throw Error("material '" + m.name + "': unknown BRDF type " + std::to_string(m.type));
        auto set = [&](uint32_t field, float v) {
            TIDE_SOA(d.materials, d.material_count, field, i) = v;
        };
        for (uint32_t c = 0; c < 3; ++c) {
            set(TIDE_MAT_ALBEDO + c, m.albedo[c]);
            set(TIDE_MAT_EMIT + c, m.emission[c]);
            set(TIDE_MAT_SPEC + c, m.specular[c]);
            set(TIDE_MAT_ETA + c, m.eta[c]);
            set(TIDE_MAT_K + c, m.k[c]);
        }
        set(TIDE_MAT_EXPONENT, m.exponent);
        set(TIDE_MAT_ALPHA, m.alpha_x);
        set(TIDE_MAT_ALPHA + 1, m.alpha_y);
        set(TIDE_MAT_IOR, m.ior);
        d.material_type.push_back(m.type | (m.flags << 8));
    }
    auto t0 = std::chrono::steady_clock::now();
    d.bvh = build_bvh(scene.triangles);
    d.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    double area = 0.0;
    std::vector<double> cum;
    std::vector<std::array<float, TIDE_LIGHT_FIELDS>> rows;
    for (uint32_t i = 0; i < d.bvh.order.size(); ++i) {
        uint32_t mi = scene.material_of[d.bvh.order[i]];
        if (mi >= scene.materials.size())
            throw Error("scene '" + scene.name + "': triangle with material index " +
                        std::to_string(mi) + " of " + std::to_string(scene.materials.size()));
        d.tri_material.push_back(mi);
        d.brdf_types.push_back(scene.materials[mi].type);
        const SceneMaterial& m = scene.materials[mi];
        if (glm::max(m.emission.r, glm::max(m.emission.g, m.emission.b)) <= 0.0f) continue;
        const Triangle& t = d.bvh.tris[i];
        glm::vec3 v0(t.v0x, t.v0y, t.v0z), e1 = glm::vec3(t.v1x, t.v1y, t.v1z) - v0,
                                           e2 = glm::vec3(t.v2x, t.v2y, t.v2z) - v0,
                                           n = glm::cross(e1, e2);
        double a = 0.5 * glm::length(glm::dvec3(n));
        if (a <= 0.0) continue;  // degenerate emitters are never hit nor sampled
        area += a;
        cum.push_back(area);
        n = glm::normalize(n);
        std::array<float, TIDE_LIGHT_FIELDS> row{};
        for (int c = 0; c < 3; ++c) {
            row[TIDE_LIGHT_V0 + c] = v0[c];
            row[TIDE_LIGHT_E1 + c] = e1[c];
            row[TIDE_LIGHT_E2 + c] = e2[c];
            row[TIDE_LIGHT_N + c] = n[c];
            row[TIDE_LIGHT_EMIT + c] = m.emission[c];
        }
        rows.push_back(row);
    }
    std::sort(d.brdf_types.begin(), d.brdf_types.end());
    d.brdf_types.erase(std::unique(d.brdf_types.begin(), d.brdf_types.end()), d.brdf_types.end());
    for (double c : cum) d.light_cdf.push_back(static_cast<float>(c / area));
    uint32_t count = static_cast<uint32_t>(rows.size());
    d.light_table.assign(TIDE_LIGHT_FIELDS * count, 0.0f);
    for (uint32_t i = 0; i < count; ++i)
        for (uint32_t f = 0; f < TIDE_LIGHT_FIELDS; ++f)
            TIDE_SOA(d.light_table, count, f, i) = rows[i][f];
    if (!d.light_cdf.empty()) d.light_cdf.back() = 1.0f;
    d.lights.count = count;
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
    b.material_type = make_buffer(context, s.material_type);
    b.light_table = make_buffer(context, s.light_table);
    b.light_cdf = make_buffer(context, s.light_cdf);
    return b;
}
}  // namespace tide
