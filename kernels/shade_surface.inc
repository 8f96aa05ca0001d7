// The shade stage, instantiated once per BRDF type of the registry (shared/brdf_list.h) as the
// generated source shade_<name>.cl (host/cl/program.cpp, shade_kernel_source), which defines
// TIDE_SHADE_KERNEL (the kernel name) and TIDE_SHADE_TYPE (a TIDE_BRDF_* constant), so every
// kernel is specialised to one model and its switches fold away.
//
// For every path in the extension queue whose material has this kernel's type, the shade code
// of shared/shade_path.h; compact then turns the flags into queues. Paths of other types are
// left to their own kernel. Escaped paths are the miss stage's (kernels/miss.cl) with a sort,
// which leaves them out of every shade kernel's range; without one, they are shaded here, in
// the kernel of TIDE_MISS_TYPE.
// Inputs: queue[o, n) of slots (o: the launch's global offset), their hit records. Outputs:
// flags, rad, org/dir, tp, sh_*.
//
// One early exit and masked stores, so PoCL can vectorize the loop over work-items (more
// early returns become a switch the vectorizer rejects).
#include "shared/shade_path.h"
#include "shared/kernel_args.h"

__kernel void TIDE_SHADE_KERNEL(TIDE_PS_PARAMS __global const uint* restrict queue,
                                uint n TIDE_KA_PARAMS(TIDE_KA_SHADE)) {
    uint i = get_global_id(0);
    if (i >= n) return;
    uint slot = queue[i];
    uint word = mat_type[ps_hit_mat[slot]], prim = ps_hit_prim[slot];
    if (shade_type_of(prim, word) != TIDE_SHADE_TYPE) return;
    shade_path(TIDE_PS_ARGS slot, TIDE_SHADE_TYPE, word, prim, prim_light, materials, mat_count,
               TIDE_LIGHT_ARGS, TIDE_TEX_ARGS, max_depth, rr_depth, seed);
}
