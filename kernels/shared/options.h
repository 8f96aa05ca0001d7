// Render options the kernels take as numbers (-DTIDE_ESTIMATOR=n). The host's enums
// (host/render/wavefront.h) static_assert that their values are these.
#ifndef TIDE_SHARED_OPTIONS_H
#define TIDE_SHARED_OPTIONS_H

// Estimators (TIDE_ESTIMATOR, --estimator): MIS of next-event estimation and BRDF sampling
// (power heuristic), next-event estimation only (emission found by BRDF sampling counts only
// at the camera and after delta lobes), or BRDF sampling only (no shadow rays; point lights
// then contribute nothing).
#define TIDE_ESTIMATOR_MIS 0
#define TIDE_ESTIMATOR_NEE 1
#define TIDE_ESTIMATOR_BSDF 2
#endif
