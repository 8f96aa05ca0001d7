// Partial renders: the linear sample ranges a film holds (metadata tide:sample_ranges, linear
// index j = sample * pixels + pixel, so a range may end inside a sample), and the checks
// that two films may be merged (same identity: app/render_args.h, disjoint ranges).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "render/image_io.h"

namespace tide::app {
using Ranges = std::vector<std::pair<uint64_t, uint64_t>>;  // [begin, end), ascending

std::string format_ranges(const Ranges& r);                          // "0:1024,2048:4096"
Ranges parse_ranges(const std::string& s, const std::string& file);  // throws tide::Error

// The union of disjoint ranges, ascending, adjacent ranges joined. Throws tide::Error naming
// both files when two overlap.
Ranges merge_ranges(const Ranges& a, const std::string& file_a, const Ranges& b,
                    const std::string& file_b);

// The preview light of a bare mesh (scene/preview.h) in a render's identity: this key with
// this value when it lit the render, absent (as in files from before it) when it did not.
inline constexpr const char* kPreviewLightKey = "tide:preview_light";
inline constexpr const char* kPreviewLightValue = "constant 1";

// Throws tide::Error naming the first identity key (render_identity, then kPreviewLightKey)
// whose values differ.
void check_same_render(const Metadata& a, const std::string& file_a, const Metadata& b,
                       const std::string& file_b);
}  // namespace tide::app
