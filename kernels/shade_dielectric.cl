// shade_dielectric: the shade stage for TIDE_BRDF_DIELECTRIC materials (see shade_surface.inc).
#include "shared/shade_common.h"
#define TIDE_SHADE_KERNEL shade_dielectric
#define TIDE_SHADE_TYPE TIDE_BRDF_DIELECTRIC
#include "shade_surface.inc"
#undef TIDE_SHADE_KERNEL
#undef TIDE_SHADE_TYPE
