// generate_path: the camera ray of one linear sample, the body of the generate stage
// (kernels/generate.cl) and the start of every megakernel path (kernels/megakernel.cl).
// Linear sample j covers pixel j % npix of the crop window (npix pixels), sample j / npix.
// Writes the path state of `slot`. OpenCL only: the path state is kernel parameters.
#ifndef TIDE_SHARED_GENERATE_PATH_H
#define TIDE_SHARED_GENERATE_PATH_H
#include "path_state.h"
#include "sampler.h"
#include "scene_types.h"
#include "special.h"
#include "vec.h"

#ifdef __OPENCL_C_VERSION__
#ifdef TIDE_FILTER_GAUSSIAN
// One axis of the Gaussian filter's offset: the Gaussian of sigma `sd` truncated to [lo, hi]
// (pixels from the pixel centre), sampled by its inverse CDF.
TIDE_FN real gaussian_offset(real sd, real lo, real hi, real u) {
    real sq = sd * RL(1.4142135623730951);
    real a = fast_erf(lo / sq), b = fast_erf(hi / sq);
    return sq * erf_inv(a + u * (b - a));
}
#endif

// Offset of the camera sample of pixel (px, py) of the crop window from its centre, drawn from
// the pixel filter itself (filter importance sampling): every sample still belongs to exactly
// one pixel, so accumulation stays a per-pixel average. Box (radius 1/2 pixel) or, with
// TIDE_FILTER_GAUSSIAN, Mitsuba's gaussian rfilter (cam.filter_stddev, radius 4 sigma) cut to
// the crop window as Mitsuba's image block cuts it: Mitsuba draws sample positions inside the
// window only, so a pixel near its edge is weighted by the part of its filter inside
// (docs/numerics.md, "Pixel filter").
TIDE_FN real2 filter_offset(Camera cam, uint px, uint py, real u1, real u2) {
#ifdef TIDE_FILTER_GAUSSIAN
    real sd = cam.filter_stddev, r = RL(4.0) * sd;
    real cx = (real)px + RL(0.5), cy = (real)py + RL(0.5);
    return (real2)(gaussian_offset(sd, fmax(-r, -cx), fmin(r, (real)cam.width - cx), u1),
                   gaussian_offset(sd, fmax(-r, -cy), fmin(r, (real)cam.height - cy), u2));
#else
    return (real2)(u1 - RL(0.5), u2 - RL(0.5));
#endif
}

// The crop-window pixel of the path slot traces (generate_path's inverse; its sample index is
// ps_sample[slot]).
TIDE_FN uint traced_pixel(TIDE_PS_PARAMS uint slot, Camera cam) {
    uint fy = ps_pixel[slot] / cam.film_width, fx = ps_pixel[slot] - fy * cam.film_width;
    return (fy - cam.crop_y) * cam.width + (fx - cam.crop_x);
}

// Remainders are computed from the quotients: LLVM turns a div/rem pair into a `freeze`
// instruction that Oclgrind 21.10's uninitialized-value checker cannot handle.
TIDE_FN void generate_path(TIDE_PS_PARAMS uint slot, ulong j, Camera cam, uint seed) {
    uint npix = cam.width * cam.height;
    uint sample = (uint)(j / npix);
    uint pixel = (uint)(j - (ulong)sample * npix);
    // Pixel of the crop window -> pixel of the full film, which keys the random numbers, so a
    // crop renders bitwise the same samples as the full film does in that window.
    uint py = pixel / cam.width, px = pixel - py * cam.width;
    uint fx = cam.crop_x + px, fy = cam.crop_y + py;
    uint film_pixel = fy * cam.film_width + fx;
    Rand4 r = sample_rand4(seed, film_pixel, sample, 0u, TIDE_RNG_CAMERA);
    real2 off = filter_offset(cam, px, py, r.a, r.b);
    real s = ((real)fx + RL(0.5) + off.x) / (real)cam.film_width + cam.ppo_x;
    real t = ((real)fy + RL(0.5) + off.y) / (real)cam.film_height + cam.ppo_y;
    Vec3 fwd = vec3(cam.fwd_x, cam.fwd_y, cam.fwd_z);
    Vec3 right = v_scale(vec3(cam.right_x, cam.right_y, cam.right_z), RL(2.0) * s - RL(1.0));
    Vec3 up = v_scale(vec3(cam.up_x, cam.up_y, cam.up_z), RL(1.0) - RL(2.0) * t);
    Vec3 eye = vec3(cam.pos_x, cam.pos_y, cam.pos_z);
#ifdef TIDE_ORTHOGRAPHIC
    // Parallel rays along the forward axis from the image plane's point.
    Vec3 d = fwd;
    eye = v_add(v_add(eye, right), up);
#else
    Vec3 d = v_normalize(v_add(v_add(fwd, right), up));
#endif
#ifdef TIDE_THIN_LENS
    // Mitsuba's thinlens: from a point uniform on the aperture disk through the pinhole ray's
    // point on the focal plane (at focus_distance along the view axis).
    Vec3 focus = v_add(eye, v_scale(d, cam.focus_distance / v_dot(d, fwd)));
    real lr = cam.lens_radius * fast_sqrt(r.c), phi = RL(2.0) * TIDE_PI * r.d;
    Vec3 ru = v_normalize(vec3(cam.right_x, cam.right_y, cam.right_z)),
         uu = v_normalize(vec3(cam.up_x, cam.up_y, cam.up_z));
    eye = v_add(eye, v_add(v_scale(ru, lr * fast_cos(phi)), v_scale(uu, lr * fast_sin(phi))));
    d = v_normalize(v_sub(focus, eye));
#endif
    // The clip planes are at fixed depth along the forward axis, so along the ray they are at
    // depth / cos(angle to the axis). The ray starts on the near plane (with near 0 the origin
    // is the camera's bit for bit) and extend stops it at the far plane.
    real inv_cos = RL(1.0) / v_dot(d, fwd);
    Vec3 org = v_add(eye, v_scale(d, cam.near_clip * inv_cos));
    ps_pixel[slot] = film_pixel;
    ps_sample[slot] = sample;
    ps_depth[slot] = 0u;
    ps_flags[slot] = TIDE_PATH_ALIVE;
    ps_org_x[slot] = org.x;
    ps_org_y[slot] = org.y;
    ps_org_z[slot] = org.z;
    ps_dir_x[slot] = d.x;
    ps_dir_y[slot] = d.y;
    ps_dir_z[slot] = d.z;
#if TIDE_PS_HAS(FAR_CLIP)
    ps_tmax[slot] = ((real)cam.far_clip - cam.near_clip) * inv_cos;
#endif
    ps_tp_r[slot] = RL(1.0);
    ps_tp_g[slot] = RL(1.0);
    ps_tp_b[slot] = RL(1.0);
    ps_rad_r[slot] = RL(0.0);
    ps_rad_g[slot] = RL(0.0);
    ps_rad_b[slot] = RL(0.0);
#if TIDE_PS_HAS(MIS)
    ps_pdf_prev[slot] = RL(0.0);
#endif
#if TIDE_PS_HAS(PICK)
    ps_prev_nx[slot] = RL(0.0);
    ps_prev_ny[slot] = RL(0.0);
    ps_prev_nz[slot] = RL(1.0);
    ps_pick_sum[slot] = RL(0.0);
#endif
#if TIDE_PS_HAS(CLAMP)
    ps_clamped[slot] = RL(0.0);
#endif
}
#endif
#endif
