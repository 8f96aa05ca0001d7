// Image files for textures and environment maps, read through OpenImageIO into linear RGB.
#pragma once
#include <string>
#include <vector>

namespace tide {
struct LinearImage {
    int width = 0, height = 0;
    std::vector<float> rgb;  // width x height x 3, row 0 at the top of the image
    bool integer = false;    // stored as 8/16/32-bit integers (else half or float)
};

// Reads `path` (any format OpenImageIO reads: PNG, JPEG, EXR, HDR, ...). As Mitsuba 3 does:
// integer images hold sRGB-encoded values, decoded to linear unless `raw`; float images are
// linear already. One or two channels (grey, grey + alpha) give grey RGB; alpha and channels
// past the third are dropped. Throws tide::Error naming the file: unreadable, empty, more than
// 2^28 pixels, or a NaN or infinite texel.
LinearImage read_linear_image(const std::string& path, bool raw);
}  // namespace tide
