// shade_rough_conductor: the shade stage for TIDE_BRDF_ROUGH_CONDUCTOR materials (see
// shade_surface.inc).
#include "shared/shade_common.h"
#define TIDE_SHADE_KERNEL shade_rough_conductor
#define TIDE_SHADE_TYPE TIDE_BRDF_ROUGH_CONDUCTOR
#include "shade_surface.inc"
#undef TIDE_SHADE_KERNEL
#undef TIDE_SHADE_TYPE
