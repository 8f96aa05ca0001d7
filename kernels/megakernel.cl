// megakernel: the whole path tracer in one kernel, for comparison with the wavefront (tide
// render --pipeline megakernel, tide bench throughput). Work-item `slot` traces the path of
// linear sample wave_begin + slot from the camera to its end, with the same per-path code as
// the stage kernels: generate_path, then per bounce extend_path (closest hit), shade_path (the
// material's BRDF type chosen at run time) and connect_path (the shadow ray). The path state
// lives in the same SoA buffers as the wavefront's, slot = work-item, so the accumulate
// kernel then adds the wave into the film exactly as after a wavefront wave: the same random
// numbers, the same float operations in the same order, the same image bit for bit.
// Inputs: the wave [wave_begin, wave_begin + n), the scene. Outputs: the path state of slots
// [0, n) (rad, flags, clamped for accumulate), counters (nan_connect).
// Not vectorized across work-items (traversal, and a data-dependent bounce loop).
#include "shared/connect_path.h"
#include "shared/extend_path.h"
#include "shared/generate_path.h"
#include "shared/kernel_args.h"
#include "shared/shade_path.h"

__kernel void megakernel(TIDE_PS_PARAMS uint n,
                         ulong wave_begin TIDE_KA_PARAMS(TIDE_KA_MEGAKERNEL)) {
    uint slot = get_global_id(0);
    if (slot >= n) return;
    generate_path(TIDE_PS_ARGS slot, wave_begin + slot, cam, seed);
    for (;;) {  // shade ends every path: at max_depth, by Russian roulette, or on a miss
        extend_path(TIDE_PS_ARGS slot, nodes, tris, prim_info TIDE_INSTANCE_ARG, tri_normals,
                    tri_uvs TIDE_BLEND_ARGS);
        uint word = mat_type[ps_hit_mat[slot]], prim = ps_hit_prim[slot];
        shade_path(TIDE_PS_ARGS slot, shade_type_of(prim, word), word, prim, prim_light, materials,
                   mat_count, TIDE_LIGHT_ARGS, TIDE_TEX_ARGS, max_depth, rr_depth, seed);
        uint flags = ps_flags[slot];
        if (flags & TIDE_PATH_SHADOW)
            connect_path(TIDE_PS_ARGS slot, nodes, tris, prim_info TIDE_INSTANCE_ARG, counters);
        if (!(flags & TIDE_PATH_ALIVE)) break;
    }
}
