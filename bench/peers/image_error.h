// `tide bench peers`: RGB images from either renderer (a Mitsuba EXR, a Tide film) and their
// error against a reference (MSE and relMSE over pixels and channels, host/render/image_error.h),
// the mean radiance.
#pragma once
#include <string>
#include <vector>

#include "render/film.h"
#include "render/image_error.h"

namespace tide::bench {
using tide::ImageError;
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

// MSE and relMSE of v against ref (tide::image_error, host/render/image_error.h). Throws
// tide::Error when the sizes differ.
ImageError image_error(const RgbImage& v, const RgbImage& ref);
// The mean over pixels and channels.
double image_mean(const RgbImage& image);
}  // namespace tide::bench
