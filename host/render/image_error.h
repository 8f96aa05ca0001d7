// Error of an image against a reference image of the same size, over pixels and RGB channels:
// MSE, mean (v - r)^2; relMSE, mean (v - r)^2 / (r^2 + 0.01) (the 0.01 keeps dark pixels from
// dominating). Also the error a reference carries itself, from its per-pixel variance: its
// expected contribution to an MSE measured against it (E[(v - r)^2] = MSE(v) + Var(r) for
// independent v and r).
#pragma once
#include <vector>

#include "render/film.h"

namespace tide {
struct ImageError {
    double mse = 0.0, rel_mse = 0.0;
};

// Throws tide::Error when the sizes differ.
ImageError image_error(const Film& image, const Film& reference);
// The same over RGB values of two images (3 floats per pixel, equal counts; the caller checks
// the sizes): a non-finite value of `image` counts as an error of infinity (a renderer that
// writes NaN must not look accurate).
ImageError image_error(const std::vector<float>& image, const std::vector<float>& reference);

// Mean over pixels and channels of the reference's squared standard error, plain and divided
// by (r^2 + 0.01): what its own noise adds, in expectation, to image_error's two figures.
ImageError reference_error(const Film& reference);
}  // namespace tide
