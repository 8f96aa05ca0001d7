#include "scene/mitsuba_ignored.h"

#include <cstring>

namespace tide {
namespace {
// The one list. An entry belongs here only if the image cannot depend on the property.
const std::vector<IgnoredProperty> kIgnored = {
    {"film", "pixel_format", "Tide writes RGB (the output file's channels, not the radiance)"},
    {"film", "component_format", "output precision: .exr output is 32-bit float"},
    {"film", "file_format", "the output format comes from the --out extension"},
    {"film", "banner", "Tide draws no banner (Mitsuba 0.6's overlay)"},
    {"film", "sample_border",
     "samples near the border: Tide samples each pixel's filter by importance, never outside"},
    {"film", "high_quality_edges", "Mitsuba 0.6's sample_border"},
    {"sensor", "id", "Tide renders the scene's only sensor, so nothing refers to it"},
    {"sensor", "focus_distance", "focus matters to thin-lens cameras; a perspective is a pinhole"},
    {"sensor", "shutter_open", "Tide's scenes are static: no motion blur to open a shutter for"},
    {"sensor", "shutter_close", "Tide's scenes are static: no motion blur to open a shutter for"},
    {"sampler", "jitter", "Tide draws independent samples: the noise differs, not the image"},
    {"sampler", "strength", "Tide draws independent samples: the noise differs, not the image"},
    {"sampler", "scramble_seed",
     "Tide draws independent samples: the noise differs, not the image"},
    {"integrator", "samples_per_pass", "how the work is split, not what is computed"},
    {"bsdf", "sample_visible", "a sampling strategy: the noise differs, not the image"},
    {"emitter", "sampling_weight",
     "how often a light is sampled: the noise differs, not the image"},
    {"texture", "accel", "CUDA texture hardware in Mitsuba; Tide interpolates in float"},
};
}  // namespace

const std::vector<IgnoredProperty>& ignored_properties() {
    return kIgnored;
}

const IgnoredProperty* ignored_property(const char* element, const char* property) {
    for (const IgnoredProperty& p : kIgnored)
        if (std::strcmp(p.element, element) == 0 && std::strcmp(p.property, property) == 0)
            return &p;
    return nullptr;
}
}  // namespace tide
