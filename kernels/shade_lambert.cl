// shade_lambert: the shade stage for TIDE_BRDF_LAMBERT materials (see shade_surface.inc).
#include "shared/shade_common.h"
#define TIDE_SHADE_KERNEL shade_lambert
#define TIDE_SHADE_TYPE TIDE_BRDF_LAMBERT
#include "shade_surface.inc"
#undef TIDE_SHADE_KERNEL
#undef TIDE_SHADE_TYPE
