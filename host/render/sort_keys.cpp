#include "render/sort_keys.h"

#include <string>

#include "error.h"
#include "scene/device_scene.h"

namespace tide {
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

SortMode default_sort(const DeviceScene& scene) {
    return scene.brdf_types.size() > 1 ? SortMode::Type : SortMode::None;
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
