// shade_phong: the shade stage for TIDE_BRDF_PHONG materials (see shade_surface.inc).
#include "shared/shade_common.h"
#define TIDE_SHADE_KERNEL shade_phong
#define TIDE_SHADE_TYPE TIDE_BRDF_PHONG
#include "shade_surface.inc"
#undef TIDE_SHADE_KERNEL
#undef TIDE_SHADE_TYPE
