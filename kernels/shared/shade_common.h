// Includes and helpers of the shade stage (shade_surface.inc).
#ifndef TIDE_SHARED_SHADE_COMMON_H
#define TIDE_SHARED_SHADE_COMMON_H
#include "brdf.h"
#include "bvh.h"  // TIDE_NO_HIT
#include "lights.h"
#include "material.h"
#include "path_state.h"
#include "rng.h"
#include "sampling.h"

// Shading normal: the geometric normal turned towards the incoming ray (two-sided surfaces).
TIDE_FN Vec3 facing_normal(Vec3 n, Vec3 dir) {
    return v_scale(n, v_dot(n, dir) < 0.0f ? 1.0f : -1.0f);
}
#endif
