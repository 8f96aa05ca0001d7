// The pipeline stages: one kernel and one .cl file each (kernels/<stage_name>.cl). Used for
// kernel names, profiling timers and log lines. Escaped paths have their own stage (miss);
// the shade stage has one kernel per BRDF type,
// in the order of the BRDF registry (kernels/shared/brdf_list.h), whose sources are generated
// from kernels/shade_surface.inc (host/cl/program.h, shade_kernel_source); the sort by shading
// key three (histogram, scan, scatter), launched only with --sort type or material. The
// megakernel (--pipeline megakernel) is all of generate, extend, shade and connect in one
// kernel, for comparison, and accumulate adds its waves into the film: neither is a stage of
// the wavefront, whose regenerate stage adds each ended path and restarts its slot.
#pragma once
#include <cstdint>

#include "kernels/shared/brdf_list.h"

namespace tide {
enum class Stage {
    Generate,
    Extend,
    SortCount,
    SortScan,
    SortScatter,
    Miss,   // escaped paths: the shade code of TIDE_MISS_TYPE for a miss (kernels/miss.cl)
    Shade,  // the shade kernel of BRDF type 0; type t is Shade + t (shade_stage)
    ShadeLast = Shade + TIDE_BRDF_TYPES - 1,
    Compact,
    Connect,
    Regenerate,
    Accumulate,
    Megakernel
};
constexpr int kStageCount = static_cast<int>(Stage::Megakernel) + 1;

constexpr Stage stage_at(int i) {
    return static_cast<Stage>(i);
}
// The shade stage of BRDF type t (TIDE_BRDF_*).
constexpr Stage shade_stage(uint32_t brdf_type) {
    return static_cast<Stage>(static_cast<int>(Stage::Shade) + static_cast<int>(brdf_type));
}
constexpr bool is_shade_stage(Stage s) {
    return s >= Stage::Shade && s <= Stage::ShadeLast;
}
// The BRDF type of a shade stage.
constexpr uint32_t shade_stage_type(Stage s) {
    return static_cast<uint32_t>(static_cast<int>(s) - static_cast<int>(Stage::Shade));
}
constexpr bool is_wavefront_stage(Stage s) {
    return s != Stage::Megakernel && s != Stage::Accumulate;
}
constexpr bool is_sort_stage(Stage s) {
    return s >= Stage::SortCount && s <= Stage::SortScatter;
}
// The stages a wavefront builds and launches only with --sort type or material: the sort's,
// and miss (without a sort, the shade kernel of TIDE_MISS_TYPE shades escaped paths).
constexpr bool needs_sort(Stage s) {
    return is_sort_stage(s) || s == Stage::Miss;
}

// The registry's name of BRDF type t ("lambert"), and its id's name ("LAMBERT").
constexpr const char* brdf_name(uint32_t brdf_type) {
#define TIDE_BRDF_NAME_(ID, name, smooth, transmissive) #name,
    constexpr const char* names[] = {TIDE_BRDF_LIST(TIDE_BRDF_NAME_)};
#undef TIDE_BRDF_NAME_
    return names[brdf_type];
}
// The registry's transmissive column: whether light passes through type t.
constexpr bool brdf_transmissive(uint32_t brdf_type) {
#define TIDE_BRDF_TRANSMISSIVE_(ID, name, smooth, transmissive) transmissive != 0,
    constexpr bool column[] = {TIDE_BRDF_LIST(TIDE_BRDF_TRANSMISSIVE_)};
#undef TIDE_BRDF_TRANSMISSIVE_
    return column[brdf_type];
}
// The registry's smooth column: whether type t has a non-delta lobe.
constexpr bool brdf_smooth(uint32_t brdf_type) {
#define TIDE_BRDF_SMOOTH_(ID, name, smooth, transmissive) smooth != 0,
    constexpr bool column[] = {TIDE_BRDF_LIST(TIDE_BRDF_SMOOTH_)};
#undef TIDE_BRDF_SMOOTH_
    return column[brdf_type];
}
constexpr const char* brdf_id_name(uint32_t brdf_type) {
#define TIDE_BRDF_ID_NAME_(ID, name, smooth, transmissive) #ID,
    constexpr const char* names[] = {TIDE_BRDF_LIST(TIDE_BRDF_ID_NAME_)};
#undef TIDE_BRDF_ID_NAME_
    return names[brdf_type];
}

constexpr const char* stage_name(Stage s) {
#define TIDE_SHADE_STAGE_NAME_(ID, name, smooth, transmissive) "shade_" #name,
    constexpr const char* shade[] = {TIDE_BRDF_LIST(TIDE_SHADE_STAGE_NAME_)};
#undef TIDE_SHADE_STAGE_NAME_
    switch (s) {
        case Stage::Generate:
            return "generate";
        case Stage::Extend:
            return "extend";
        case Stage::SortCount:
            return "sort_count";
        case Stage::SortScan:
            return "sort_scan";
        case Stage::SortScatter:
            return "sort_scatter";
        case Stage::Miss:
            return "miss";
        case Stage::Compact:
            return "compact";
        case Stage::Connect:
            return "connect";
        case Stage::Regenerate:
            return "regenerate";
        case Stage::Accumulate:
            return "accumulate";
        case Stage::Megakernel:
            return "megakernel";
        default:
            return shade[shade_stage_type(s)];
    }
}
static_assert(kStageCount == 11 + TIDE_BRDF_TYPES, "every stage named in stage_name");
}  // namespace tide
