// The pipeline stages: one kernel and one .cl file each (kernels/<stage_name>.cl). Used for
// kernel names, profiling timers and log lines. The shade stage has one kernel per BRDF type,
// in the order of the TIDE_BRDF_* constants; the sort by shading key three (histogram, scan,
// scatter), launched only with --sort type or material. The megakernel (--pipeline megakernel)
// is all of generate, extend, shade and connect in one kernel, for comparison; it is no stage
// of the wavefront.
#pragma once
#include <array>
#include <cstdint>

namespace tide {
enum class Stage {
    Generate,
    Extend,
    SortCount,
    SortScan,
    SortScatter,
    ShadeLambert,
    ShadeMirror,
    ShadeDielectric,
    ShadePhong,
    ShadeBlinnPhong,
    ShadeRoughConductor,
    ShadePlastic,
    ShadeRoughPlastic,
    Compact,
    Connect,
    Accumulate,
    Megakernel
};
constexpr int kStageCount = 17;

constexpr Stage stage_at(int i) {
    return static_cast<Stage>(i);
}
// The shade stage of BRDF type t (TIDE_BRDF_*).
constexpr Stage shade_stage(uint32_t brdf_type) {
    return static_cast<Stage>(static_cast<int>(Stage::ShadeLambert) + static_cast<int>(brdf_type));
}
constexpr bool is_shade_stage(Stage s) {
    return s >= Stage::ShadeLambert && s <= Stage::ShadeRoughPlastic;
}
constexpr bool is_wavefront_stage(Stage s) {
    return s != Stage::Megakernel;
}
constexpr bool is_sort_stage(Stage s) {
    return s >= Stage::SortCount && s <= Stage::SortScatter;
}

constexpr const char* stage_name(Stage s) {
    constexpr const char* names[] = {"generate",
                                     "extend",
                                     "sort_count",
                                     "sort_scan",
                                     "sort_scatter",
                                     "shade_lambert",
                                     "shade_mirror",
                                     "shade_dielectric",
                                     "shade_phong",
                                     "shade_blinn_phong",
                                     "shade_rough_conductor",
                                     "shade_plastic",
                                     "shade_rough_plastic",
                                     "compact",
                                     "connect",
                                     "accumulate",
                                     "megakernel"};
    return names[static_cast<int>(s)];
}
}  // namespace tide
