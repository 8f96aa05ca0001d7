// miss: the shade stage of escaped paths. For every path in queue[o, n) (o: the launch's
// global offset) whose extension ray hit nothing, the shade code of shared/shade_path.h with
// the miss type (TIDE_MISS_TYPE) and prim TIDE_NO_HIT as constants: the environment's
// MIS-weighted radiance, the AOV record of a camera ray that escaped, and flags that end the
// path; everything a hit would compute folds away. Launched only with a sort, over the miss
// key's range of the sorted queue (paths that hit are in the shade kernels' ranges); without
// one, the shade kernel of TIDE_MISS_TYPE shades escaped paths among the others, since
// a vectorized kernel computes every lane of the queue it walks anyway.
// Inputs: the slots' hit records (ps_hit_prim, ps_hit_mat), dir, tp, the MIS state. Outputs:
// flags, rad (and clamped, aov).
#include "shared/kernel_args.h"
#include "shared/shade_path.h"

__kernel void miss(TIDE_PS_PARAMS __global const uint* restrict queue,
                   uint n TIDE_KA_PARAMS(TIDE_KA_SHADE)) {
    uint i = get_global_id(0);
    if (i >= n) return;
    uint slot = queue[i];
    shade_path(TIDE_PS_ARGS slot, TIDE_MISS_TYPE, mat_type[ps_hit_mat[slot]], TIDE_NO_HIT,
               prim_light, materials, mat_count, TIDE_LIGHT_ARGS, TIDE_TEX_ARGS, max_depth,
               rr_depth, seed);
}
