// generate: camera rays for one wave of samples.
// Inputs: the wave's first linear sample index; sample j covers pixel j % npix, sample j / npix.
// Outputs: the path state of slots [0, n) and the extension queue holding slots 0..n-1.
#include "shared/path_state.h"
#include "shared/rng.h"
#include "shared/scene_types.h"
#include "shared/vec.h"

// Remainders are computed from the quotients: LLVM turns a div/rem pair into a `freeze`
// instruction that Oclgrind 21.10's uninitialized-value checker cannot handle.
__kernel void generate(TIDE_PS_PARAMS __global uint* restrict queue, uint n, ulong wave_begin,
                       Camera cam, uint seed) {
    uint slot = get_global_id(0);
    if (slot >= n) return;
    uint npix = cam.width * cam.height;
    ulong j = wave_begin + slot;
    uint sample = (uint)(j / npix);
    uint pixel = (uint)(j - (ulong)sample * npix);
    Rand4 r = rand4(seed, pixel, sample, 0u, TIDE_RNG_CAMERA);
    uint py = pixel / cam.width, px = pixel - py * cam.width;
    float s = ((float)px + r.a) / (float)cam.width;
    float t = ((float)py + r.b) / (float)cam.height;
    Vec3 d = vec3(cam.fwd_x, cam.fwd_y, cam.fwd_z);
    d = v_add(d, v_scale(vec3(cam.right_x, cam.right_y, cam.right_z), 2.0f * s - 1.0f));
    d = v_add(d, v_scale(vec3(cam.up_x, cam.up_y, cam.up_z), 1.0f - 2.0f * t));
    d = v_normalize(d);
    ps_pixel[slot] = pixel;
    ps_sample[slot] = sample;
    ps_depth[slot] = 0u;
    ps_flags[slot] = TIDE_PATH_ALIVE;
    ps_org_x[slot] = cam.pos_x;
    ps_org_y[slot] = cam.pos_y;
    ps_org_z[slot] = cam.pos_z;
    ps_dir_x[slot] = d.x;
    ps_dir_y[slot] = d.y;
    ps_dir_z[slot] = d.z;
    ps_tp_r[slot] = 1.0f;
    ps_tp_g[slot] = 1.0f;
    ps_tp_b[slot] = 1.0f;
    ps_rad_r[slot] = 0.0f;
    ps_rad_g[slot] = 0.0f;
    ps_rad_b[slot] = 0.0f;
    ps_pdf_prev[slot] = 0.0f;
    queue[slot] = slot;
}
