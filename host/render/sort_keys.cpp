#include "render/sort_keys.h"

#include <string>

#include "error.h"
#include "scene/device_scene.h"

namespace tide {
// Measured by tide_sort_bench on PoCL (2 CPU threads, 256x256, 4 spp; bench/README.md has the
// table), with the shade kernels vectorized: a vectorized kernel computes every lane of the
// queue it walks, so without a sort each of k shade kernels costs about a whole queue's shading.
// Shade milliseconds per bounce (profiling events), no sort against by type, sort included:
// 2 types 4.44 against 3.48; 4 types 9.20 against 3.77 (samples/s +28%); 8 types 71.8 against
// 9.8 (samples/s 2.1x). With one type the sort only costs its ~0.35 ms. Sorting also by
// material never beat sorting by type in shade time. Hence: sort by type from 2 types on.
// A sort also gives escaped paths their own stage (kernels/miss.cl), which pays with an
// environment: without a sort the miss type's kernel computes a whole shading per escaped
// lane. One-type scenes under an environment, 256x256, 32 spp, samples/s --sort none against
// type: sphere-frame 4.13M against 5.00M (medians of 3), thinlens 2.99M against 3.20M. Hence
// also a sort for any scene with an environment.
SortMode default_sort(const DeviceScene& scene) {
    return scene.brdf_types.size() >= 2 || scene.features.environment ? SortMode::Type
                                                                      : SortMode::None;
}

SortKeys make_sort_keys(SortMode mode, const std::vector<uint32_t>& material_type) {
    SortKeys k;
    k.of_material.assign(material_type.size(), 0u);
    k.miss_key = k.count++;
    for (uint32_t t = 0; t < TIDE_BRDF_TYPES; ++t) {
        k.type_begin[t] = k.count;
        if (mode == SortMode::Material) {
            for (size_t m = 0; m < material_type.size(); ++m)
                if (TIDE_MAT_TYPE_OF(material_type[m]) == t) k.of_material[m] = k.count++;
        } else {
            for (size_t m = 0; m < material_type.size(); ++m)
                if (TIDE_MAT_TYPE_OF(material_type[m]) == t) k.of_material[m] = k.count;
            ++k.count;
        }
    }
    k.type_begin[TIDE_BRDF_TYPES] = k.count;
    if (k.count > kMaxSortKeys)
        throw Error("--sort material: " + std::to_string(material_type.size()) +
                    " materials, more than the " + std::to_string(kMaxSortKeys - TIDE_BRDF_TYPES) +
                    " the sort handles; use --sort type");
    return k;
}
}  // namespace tide
