// generate: camera rays for one wave of samples.
// Inputs: the wave's first linear sample index; sample j covers pixel j % npix of the crop
// window (npix pixels), sample j / npix.
// Outputs: the path state of slots [0, n) (shared/generate_path.h) and the extension queue
// holding slots 0..n-1.
#include "shared/generate_path.h"
#include "shared/kernel_args.h"

__kernel void generate(TIDE_PS_PARAMS __global uint* restrict queue, uint n,
                       ulong wave_begin TIDE_KA_PARAMS(TIDE_KA_GENERATE)) {
    uint slot = get_global_id(0);
    if (slot >= n) return;
    generate_path(TIDE_PS_ARGS slot, wave_begin, cam, seed);
    queue[slot] = slot;
}
