#include "scene/texture_io.h"

#include <OpenImageIO/imageio.h>

#include <cmath>

#include "error.h"

namespace tide {
namespace {
// The sRGB transfer function, inverted (IEC 61966-2-1), as Mitsuba's srgb_to_linear.
float srgb_decode(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
}  // namespace

LinearImage read_linear_image(const std::string& path, bool raw) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(path + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    const int w = spec.width, h = spec.height, nc = spec.nchannels;
    if (w <= 0 || h <= 0 || nc <= 0) throw Error(path + ": the image is empty");
    if (static_cast<uint64_t>(w) * h > (1u << 28))
        throw Error(path + ": " + std::to_string(w) + "x" + std::to_string(h) +
                    " pixels, more than 2^28");
    std::vector<float> px(static_cast<size_t>(w) * h * nc);
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, px.data()))
        throw Error(path + ": cannot read image: " + in->geterror());
    LinearImage img;
    img.width = w;
    img.height = h;
    img.integer = !spec.format.is_floating_point();
    const bool decode = img.integer && !raw;
    img.rgb.resize(static_cast<size_t>(w) * h * 3);
    for (size_t i = 0; i < static_cast<size_t>(w) * h; ++i)
        for (int c = 0; c < 3; ++c) {
            float v = px[i * nc + (nc >= 3 ? c : 0)];
            if (!std::isfinite(v))
                throw Error(path + ": texel (" + std::to_string(i % w) + ", " +
                            std::to_string(i / w) + ") is " + (std::isnan(v) ? "NaN" : "infinite"));
            img.rgb[3 * i + c] = decode ? srgb_decode(v) : v;
        }
    return img;
}
}  // namespace tide
