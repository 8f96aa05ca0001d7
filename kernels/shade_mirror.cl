// shade_mirror: the shade stage for TIDE_BRDF_MIRROR materials (see shade_surface.inc).
#include "shared/shade_common.h"
#define TIDE_SHADE_KERNEL shade_mirror
#define TIDE_SHADE_TYPE TIDE_BRDF_MIRROR
#include "shade_surface.inc"
#undef TIDE_SHADE_KERNEL
#undef TIDE_SHADE_TYPE
