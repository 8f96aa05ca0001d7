// extend: closest hit for every ray in the current extension queue (shared/extend_path.h).
// Inputs: queue[0, n) of slots; their org/dir. Outputs per slot: the hit record (hit_*).
#include "shared/extend_path.h"
#include "shared/kernel_args.h"

__kernel void extend(TIDE_PS_PARAMS __global const uint* restrict queue,
                     uint n TIDE_KA_PARAMS(TIDE_KA_EXTEND)) {
    uint i = get_global_id(0);
    if (i >= n) return;
    extend_path(TIDE_PS_ARGS queue[i], nodes, tris, prim_info TIDE_INSTANCE_ARG, tri_normals,
                tri_uvs TIDE_BLEND_ARGS);
}
