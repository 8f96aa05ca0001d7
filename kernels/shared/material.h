// A material's BRDF parameters gathered from the field-major material table.
#ifndef TIDE_SHARED_MATERIAL_H
#define TIDE_SHARED_MATERIAL_H
#include "brdf_common.h"
#include "scene_types.h"

TIDE_FN BrdfParams material_params(TIDE_GLOBAL const float* table, uint count, uint word, uint i) {
    BrdfParams m;
    m.type = TIDE_MAT_TYPE_OF(word);
    m.flags = TIDE_MAT_FLAGS_OF(word);
    m.kd = soa_vec3(table, count, TIDE_MAT_ALBEDO, i);
    m.ks = soa_vec3(table, count, TIDE_MAT_SPEC, i);
    m.eta = soa_vec3(table, count, TIDE_MAT_ETA, i);
    m.k = soa_vec3(table, count, TIDE_MAT_K, i);
    m.exponent = TIDE_SOA(table, count, TIDE_MAT_EXPONENT, i);
    m.ax = TIDE_SOA(table, count, TIDE_MAT_ALPHA, i);
    m.ay = TIDE_SOA(table, count, TIDE_MAT_ALPHA + 1u, i);
    m.ior = TIDE_SOA(table, count, TIDE_MAT_IOR, i);
    m.coat = table + (uint)TIDE_SOA(table, count, TIDE_MAT_COAT, i);
#ifdef TIDE_PRINCIPLED
    // A principled material's parameter table takes the coat table's place (brdf_principled.h).
    if (m.type == TIDE_BRDF_PRINCIPLED || m.type == TIDE_BRDF_PRINCIPLED_TRANS ||
        m.type == TIDE_BRDF_PRINCIPLED_THIN)
        m.coat = table + (uint)TIDE_SOA(table, count, TIDE_MAT_PRINCIPLED, i);
#endif
#ifdef TIDE_MASK
    m.opacity = clamp01(TIDE_SOA(table, count, TIDE_MAT_OPACITY, i));
    m.cross = 0;
#endif
    return m;
}
#endif
