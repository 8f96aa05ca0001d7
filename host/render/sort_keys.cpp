#include "render/sort_keys.h"

#include <string>

#include "error.h"
#include "scene/device_scene.h"

namespace tide {
const char* pipeline_name(Pipeline p) {
    return p == Pipeline::Megakernel ? "megakernel" : "wavefront";
}

const char* sort_mode_name(SortMode m) {
    switch (m) {
        case SortMode::Auto:
            return "auto";
        case SortMode::None:
            return "none";
        case SortMode::Type:
            return "type";
        case SortMode::Material:
            return "material";
    }
    return "?";
}

// Measured by tide_sort_bench on PoCL (2 CPU threads; bench/README.md has the table): with 8
// BRDF types, sorting by type gave 14-23% more samples/s than no sort, with specialized and
// generic kernels alike; with 4 types the difference was within the run-to-run noise (-6% to
// +16%), and with one type the sort only costs its ~0.65 ms per bounce. Sorting also by
// material never beat sorting by type consistently. Hence: sort by type above 4 types.
SortMode default_sort(const DeviceScene& scene) {
    return scene.brdf_types.size() > 4 ? SortMode::Type : SortMode::None;
}

SortKeys make_sort_keys(SortMode mode, const std::vector<uint32_t>& material_type,
                        uint32_t miss_type) {
    SortKeys k;
    k.of_material.assign(material_type.size(), 0u);
    for (uint32_t t = 0; t < TIDE_BRDF_TYPES; ++t) {
        k.type_begin[t] = k.count;
        if (t == miss_type) k.miss_key = k.count++;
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
