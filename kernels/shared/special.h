// Special functions the OpenCL C library lacks.
#ifndef TIDE_SHARED_SPECIAL_H
#define TIDE_SHARED_SPECIAL_H
#include "compat.h"

// Inverse error function (Giles 2010, single-precision polynomial), on fast_log so that
// the loops using it can vectorize.
TIDE_FN real erf_inv(real x) {
    real w = -fast_log(fmax((RL(1.0) - x) * (RL(1.0) + x), RL(1e-30))), p;
    if (w < RL(5.0)) {
        w = w - RL(2.5);
        p = RL(2.81022636e-08);
        p = RL(3.43273939e-07) + p * w;
        p = -RL(3.5233877e-06) + p * w;
        p = -RL(4.39150654e-06) + p * w;
        p = RL(0.00021858087) + p * w;
        p = -RL(0.00125372503) + p * w;
        p = -RL(0.00417768164) + p * w;
        p = RL(0.246640727) + p * w;
        p = RL(1.50140941) + p * w;
    } else {
        w = sqrt(w) - RL(3.0);
        p = -RL(0.000200214257);
        p = RL(0.000100950558) + p * w;
        p = RL(0.00134934322) + p * w;
        p = -RL(0.00367342844) + p * w;
        p = RL(0.00573950773) + p * w;
        p = -RL(0.0076224613) + p * w;
        p = RL(0.00943887047) + p * w;
        p = RL(1.00167406) + p * w;
        p = RL(2.83297682) + p * w;
    }
    return p * x;
}
#endif
