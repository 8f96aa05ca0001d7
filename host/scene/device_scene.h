// The scene in device layout: BVH nodes and triangles in leaf order, a material index per
// triangle, the material table, the light table, and the -D options the kernels need for it.
#pragma once
#include <CL/opencl.hpp>
#include <string>
#include <vector>

#include "bvh/bvh.h"
#include "kernels/shared/scene_types.h"
#include "scene/scene.h"

namespace tide {
static_assert(sizeof(Triangle) == 36, "Triangle layout differs between C++ and OpenCL");
static_assert(sizeof(BvhNode) == 64, "BvhNode layout differs between C++ and OpenCL");
static_assert(sizeof(Camera) == 96, "Camera layout differs between C++ and OpenCL");
static_assert(sizeof(LightInfo) == 16, "LightInfo layout differs between C++ and OpenCL");
static_assert(sizeof(FilmPixel) == 64, "FilmPixel layout differs between C++ and OpenCL");
static_assert(sizeof(Counters) == 16, "Counters layout differs between C++ and OpenCL");

struct DeviceScene {
    Bvh bvh;
    std::vector<uint32_t> tri_material;   // leaf order
    std::vector<float> materials;         // TIDE_MAT_FIELDS x material count, field-major
    std::vector<uint32_t> material_type;  // type | flags << 8, per material
    uint32_t material_count = 0;
    std::vector<uint32_t> brdf_types;  // the BRDF types present, ascending
    std::vector<float> light_table;    // TIDE_LIGHT_FIELDS x light count, field-major
    std::vector<float> light_cdf;      // by area, last entry 1
    LightInfo lights{};
    double build_seconds = 0.0;  // BVH build time
    bool gaussian_filter = false;

    std::string build_options() const;  // -D options for this scene's features
};

// Throws tide::Error for scenes the device cannot render (no triangles, bad material index).
DeviceScene prepare_scene(const Scene& scene);

struct SceneBuffers {
    cl::Buffer nodes, tris, tri_material, material_type, materials, light_table, light_cdf;
};
SceneBuffers upload_scene(const cl::Context& context, const DeviceScene& s);
}  // namespace tide
