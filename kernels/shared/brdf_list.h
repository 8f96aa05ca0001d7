// The BRDF registry: one line per model, read by OpenCL C and C++ alike. Everything that is
// per BRDF type follows from this list:
//   - the type ids TIDE_BRDF_<ID> (the position in the list) and their count TIDE_BRDF_TYPES;
//   - the dispatch of brdf_eval, brdf_pdf, brdf_sample and the two predicates (brdf.h), which
//     the megakernel switches on at run time and a shade kernel folds to one model;
//   - the shade stages and their names shade_<name> (host/cl/stage.h);
//   - the shade kernel sources shade_<name>.cl, generated from kernels/shade_surface.inc
//     (host/cl/program.cpp, shade_kernel_source);
//   - the names `tide info` prints (brdf_name).
// A model provides <name>_eval(m, wo, wi) and <name>_pdf(m, wo, wi) when it has a smooth
// (non-delta) lobe, and always <name>_sample(m, wo, u1, u2, u3), in a header brdf.h includes.
//
// X(ID, name, smooth, transmissive):
//   smooth        1: has a non-delta lobe, so next-event estimation applies; 0: delta only
//   transmissive  1: light passes through (the normal keeps its winding; wo.z < 0 is inside)
// Adding a model: its header, one line here, its loader mapping, its tests (docs/brdfs.md).
#ifndef TIDE_SHARED_BRDF_LIST_H
#define TIDE_SHARED_BRDF_LIST_H

#define TIDE_BRDF_LIST(X)                                                                    \
    X(LAMBERT, lambert, 1, 0)                   /* f = kd / pi */                            \
    X(MIRROR, mirror, 0, 0)                     /* delta reflection tinted by ks */          \
    X(DIELECTRIC, dielectric, 0, 1)             /* smooth glass: exact Fresnel, TIR */       \
    X(PHONG, phong, 1, 0)                       /* modified Phong (Lafortune, Willems) */    \
    X(BLINN_PHONG, blinn_phong, 1, 0)           /* Blinn-Phong D, Cook-Torrance G, F */      \
    X(ROUGH_CONDUCTOR, rough_conductor, 1, 0)   /* GGX or Beckmann D, Smith G */             \
    X(PLASTIC, plastic, 1, 0)                   /* diffuse under a smooth dielectric coat */ \
    X(ROUGH_PLASTIC, rough_plastic, 1, 0)       /* diffuse under a GGX dielectric coat */    \
    X(THIN_DIELECTRIC, thin_dielectric, 0, 1)   /* a thin slab: reflect or pass straight */  \
    X(ROUGH_DIELECTRIC, rough_dielectric, 1, 1) /* rough glass: GGX or Beckmann, Walter */   \
    X(PRINCIPLED, principled, 1, 0)             /* Mitsuba's principled, opaque */           \
    X(PRINCIPLED_TRANS, principled_trans, 1, 1) /* principled with spec_trans (same code) */ \
    X(PRINCIPLED_THIN, principled_thin, 1, 1)   /* Mitsuba's principledthin: a thin sheet */

#define TIDE_BRDF_ID_(ID, name, smooth, transmissive) TIDE_BRDF_##ID,
enum { TIDE_BRDF_LIST(TIDE_BRDF_ID_) TIDE_BRDF_TYPES };
#undef TIDE_BRDF_ID_
#endif
