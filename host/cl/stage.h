// The pipeline stages: one kernel and one .cl file each. Used for kernel names, profiling
// timers and log lines.
#pragma once
#include <array>

namespace tide {
enum class Stage { Generate, Extend, ShadeLambert, Compact, Connect, Accumulate };
constexpr int kStageCount = 6;

constexpr std::array<Stage, kStageCount> kAllStages = {Stage::Generate,     Stage::Extend,
                                                       Stage::ShadeLambert, Stage::Compact,
                                                       Stage::Connect,      Stage::Accumulate};

// Kernel name; the kernel lives in kernels/<name>.cl.
constexpr const char* stage_name(Stage s) {
    constexpr const char* names[] = {"generate", "extend",  "shade_lambert",
                                     "compact",  "connect", "accumulate"};
    return names[static_cast<int>(s)];
}
}  // namespace tide
