// The rough dielectric coat of Mitsuba's roughplastic, tabulated as Mitsuba tabulates it
// (docs/brdfs.md, "Rough plastic"): the light a rough interface of relative index eta lets
// through, for incidence cosines mu = 0, 1/63, ..., 1, and the fraction of diffuse light it
// reflects back inside.
#pragma once
#include <vector>

#include "kernels/shared/brdf_common.h"

namespace tide {
// TIDE_COAT_TABLE_SIZE floats (layout in kernels/shared/brdf_common.h): T(mu) at
// TIDE_COAT_RES cosines, then the internal diffuse reflectance. Cached by the arguments.
const std::vector<float>& rough_coat_table(float alpha, float eta, bool beckmann);
}  // namespace tide
