// Mitsuba properties that Tide reads past with a warning instead of an error: those whose
// omission cannot change the rendered image (output encodings, sampling strategies, names).
// Every other property an element does not read is an error (XmlReader::check_read).
#pragma once
#include <vector>

namespace tide {
struct IgnoredProperty {
    const char* element;   // tag of the element holding it: film, sensor, sampler, ...
    const char* property;  // its name attribute ("id": the element's id attribute)
    const char* reason;    // printed with the warning
};

// The entry for property `property` of an element with tag `element`, or nullptr.
const IgnoredProperty* ignored_property(const char* element, const char* property);
// The whole list (for `tide plugins`).
const std::vector<IgnoredProperty>& ignored_properties();
}  // namespace tide
