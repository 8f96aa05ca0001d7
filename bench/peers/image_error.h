// `tide bench peers`: RGB images from either renderer (a Mitsuba EXR, a Tide film) and their
// error against a reference: MSE and relMSE over pixels and channels, the mean radiance.
// Kept apart from the bench's driving code so that another bench can share it.
#pragma once
#include <string>
#include <vector>

#include "render/film.h"

namespace tide::bench {
struct RgbImage {
    int width = 0, height = 0;
    std::vector<float> rgb;  // 3 floats per pixel, row by row
};

// The R, G, B channels of an image file (OpenImageIO). Throws tide::Error when the file cannot
// be read or has no R, G, B channels.
RgbImage read_rgb(const std::string& path);
// A float RGB EXR (no film sums). Throws tide::Error on a failed write.
void write_rgb(const std::string& path, const RgbImage& image);
RgbImage film_rgb(const Film& film);

struct ImageError {
    double mse = 0.0;      // mean over pixels and channels of (v - r)^2
    double rel_mse = 0.0;  // the same of (v - r)^2 / (r^2 + 0.01)
};
// Throws tide::Error when the sizes differ. Non-finite values of `v` count as errors of
// infinity (a renderer that writes NaN must not look accurate).
ImageError image_error(const RgbImage& v, const RgbImage& ref);
// The mean over pixels and channels.
double image_mean(const RgbImage& image);
}  // namespace tide::bench
