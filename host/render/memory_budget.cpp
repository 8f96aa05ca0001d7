#include "render/memory_budget.h"

#include <algorithm>
#include <string>

#include "error.h"
#include "kernels/shared/aov.h"
#include "render/megakernel.h"
#include "render/render.h"
#include "render/sort_keys.h"
#include "render/wavefront.h"

namespace tide {
namespace {
template <typename T>
uint64_t bytes(const std::vector<T>& v) {
    return static_cast<uint64_t>(v.size()) * sizeof(T);
}
}  // namespace

std::string format_bytes(uint64_t b) {
    char buf[32];
    if (b >= (1u << 20))
        std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(b) / (1 << 20));
    else if (b >= 1024)
        std::snprintf(buf, sizeof buf, "%.1f KiB", static_cast<double>(b) / 1024);
    else
        std::snprintf(buf, sizeof buf, "%llu bytes", static_cast<unsigned long long>(b));
    return buf;
}

size_t pool_paths(const DeviceInfo& device, size_t per_path, size_t field_bytes, size_t paths,
                  uint64_t max_paths) {
    const uint64_t budget = device.global_mem / 2;
    const uint64_t fit = std::min<uint64_t>(budget / per_path, device.max_alloc / field_bytes);
    const uint64_t n =
        paths ? paths
              : std::min<uint64_t>({fit, kDefaultMaxPaths, std::max<uint64_t>(max_paths, 1)});
    if (n > fit || n > UINT32_MAX)
        throw Error("--paths " + std::to_string(n) + " needs " + format_bytes(n * per_path) +
                    " of device memory (" + std::to_string(per_path) +
                    " bytes per path); the device has " + format_bytes(device.global_mem) +
                    ", largest buffer " + format_bytes(device.max_alloc) + ": at most " +
                    std::to_string(fit) + " paths");
    return static_cast<size_t>(n);
}

uint64_t scene_bytes(const DeviceScene& s) {
    return bytes(s.bvh.nodes) + bytes(s.bvh.tris) + bytes(s.bvh.instances) + bytes(s.prim_info) +
           bytes(s.prim_light) + bytes(s.tri_normals) + bytes(s.tri_uvs) + bytes(s.materials) +
           bytes(s.material_type) + bytes(s.tex_info) + bytes(s.tex_params) + bytes(s.texels) +
           bytes(s.env_dist) + bytes(s.light_table) + bytes(s.light_cdf) +
           bytes(s.light_bvh.nodes) + bytes(s.light_bvh.trail);
}

uint64_t film_pixel_bytes(const DeviceScene& scene) {
    return sizeof(FilmPixel) + (scene.features.aov ? TIDE_AOV_CHANNELS * sizeof(int64_t) : 0);
}

size_t paths_for_budget(const DeviceScene& scene, const Camera& camera, const RenderOptions& o,
                        const DeviceInfo& device) {
    const SortMode sort = o.pipeline.sort == SortMode::Auto ? default_sort(scene) : o.pipeline.sort;
    const uint32_t groups = path_state_groups(scene, o.integrator, o.pipeline.kernels);
    const Precision precision = o.integrator.precision;
    const uint64_t per_path =
        o.pipeline.pipeline == Pipeline::Megakernel
            ? Megakernel::bytes_per_path(groups, precision)
            : Wavefront::bytes_per_path(groups, sort, precision, film_pixel_bytes(scene));
    const uint64_t fixed = scene_bytes(scene) + static_cast<uint64_t>(camera.width) *
                                                    camera.height * film_pixel_bytes(scene);
    const uint64_t budget = o.memory_budget;
    const uint64_t fit = budget > fixed ? (budget - fixed) / per_path : 0;
    std::string sizes = "scene " + format_bytes(scene_bytes(scene)) + " + film " +
                        format_bytes(fixed - scene_bytes(scene)) + " + " +
                        std::to_string(per_path) + " bytes per path";
    if (budget > device.global_mem)
        throw Error("--memory " + format_bytes(budget) + " exceeds the device's " +
                    format_bytes(device.global_mem));
    if (fit < kMinPaths)
        throw Error("--memory " + format_bytes(budget) + " is too small: " + sizes +
                    " x at least " + std::to_string(kMinPaths) + " paths needs " +
                    format_bytes(fixed + kMinPaths * per_path));
    if (o.paths > fit)
        throw Error("--paths " + std::to_string(o.paths) + " does not fit --memory " +
                    format_bytes(budget) + ": " + sizes + " leaves room for " +
                    std::to_string(fit) + " paths");
    const uint64_t samples = static_cast<uint64_t>(camera.width) * camera.height * o.spp;
    return o.paths ? o.paths
                   : static_cast<size_t>(std::min<uint64_t>(
                         {fit, kDefaultMaxPaths, std::max<uint64_t>(samples, 1)}));
}
}  // namespace tide
