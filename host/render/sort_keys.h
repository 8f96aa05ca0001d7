// Pipeline choices that never change the image: wavefront or megakernel (--pipeline), how the
// shade stage gets its paths (--sort), what the kernels are specialized for (--kernels), and the
// key numbering of the counting sort after extend (kernels/sort_*.cl).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "kernels/shared/brdf_common.h"
#include "kernels/shared/scene_types.h"
#include "render/enum_names.h"

namespace tide {
struct DeviceScene;

// none: every shade kernel runs over the whole extension queue and skips paths of other
// types. type: the queue is sorted by BRDF type and each shade kernel runs over its type's
// range. material: as type, and within a type by material. Auto: default_sort(scene).
enum class SortMode { Auto, None, Type, Material };
constexpr EnumName<SortMode> kSortModeNames[] = {{SortMode::Auto, "auto"},
                                                 {SortMode::None, "none"},
                                                 {SortMode::Type, "type"},
                                                 {SortMode::Material, "material"}};
constexpr const auto& enum_names(SortMode) {
    return kSortModeNames;
}
// specialized: the kernels are built for the scene's features (DeviceScene::build_options);
// generic: for every feature, one build for any scene (DeviceScene::generic_features).
enum class KernelMode { Specialized, Generic };
constexpr EnumName<KernelMode> kKernelModeNames[] = {{KernelMode::Specialized, "specialized"},
                                                     {KernelMode::Generic, "generic"}};
constexpr const auto& enum_names(KernelMode) {
    return kKernelModeNames;
}
// wavefront: one kernel per stage, queues between them (host/render/wavefront.h). megakernel:
// the same code as one kernel that traces a path from the camera to its end
// (host/render/megakernel.h), for comparison.
enum class Pipeline { Wavefront, Megakernel };
constexpr EnumName<Pipeline> kPipelineNames[] = {{Pipeline::Wavefront, "wavefront"},
                                                 {Pipeline::Megakernel, "megakernel"}};
constexpr const auto& enum_names(Pipeline) {
    return kPipelineNames;
}

struct PipelineSettings {
    SortMode sort = SortMode::Auto;  // wavefront only
    KernelMode kernels = KernelMode::Specialized;
    Pipeline pipeline = Pipeline::Wavefront;
};

// The default sort for a scene (--sort auto): by type when the scene has 2 or more BRDF
// types or an environment, else none; the measurements behind the rule are in sort_keys.cpp
// and bench/README.md.
SortMode default_sort(const DeviceScene& scene);

// The miss key first (escaped paths, the miss stage's: kernels/miss.cl), then keys in
// ascending BRDF type; within type t, with --sort material one key per material of type t in
// index order (--sort type: one key for the type). The keys of type t are then
// [type_begin[t], type_begin[t + 1]), and its shade kernel's range of the sorted queue runs
// from the first of them to the end of the last.
struct SortKeys {
    std::vector<uint32_t> of_material;  // key of each material
    uint32_t miss_key = 0;
    uint32_t count = 0;  // number of keys
    std::array<uint32_t, TIDE_BRDF_TYPES + 1> type_begin{};
};
// `material_type`: type | flags << 8 per material (DeviceScene::material_type).
SortKeys make_sort_keys(SortMode mode, const std::vector<uint32_t>& material_type);

// Above this many keys, --sort material is refused: the histogram has keys x blocks counters,
// zeroed, scanned and read back every bounce.
constexpr uint32_t kMaxSortKeys = 1024;
}  // namespace tide
