// connect: any-hit test of every shadow ray in the shadow queue (shared/connect_path.h); an
// unoccluded ray adds its precomputed contribution to the path's radiance.
// Inputs: shadow queue[0, n) of slots; their sh_*. Outputs: rad_rgb, clamped, counters
// (nan_connect).
#include "shared/connect_path.h"
#include "shared/kernel_args.h"

__kernel void connect(TIDE_PS_PARAMS __global const uint* restrict queue,
                      uint n TIDE_KA_PARAMS(TIDE_KA_CONNECT)) {
    uint i = get_global_id(0);
    if (i >= n) return;
    connect_path(TIDE_PS_ARGS queue[i], nodes, tris, prim_info TIDE_INSTANCE_ARG, counters);
}
