#include "peers/image_error.h"

#include <OpenImageIO/imageio.h>

#include <memory>

#include "error.h"

namespace tide::bench {
RgbImage read_rgb(const std::string& path) {
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) throw Error("cannot read " + path + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    int r = spec.channelindex("R"), g = spec.channelindex("G"), b = spec.channelindex("B");
    if (r < 0 || g != r + 1 || b != r + 2) throw Error(path + ": no consecutive R, G, B channels");
    RgbImage img;
    img.width = spec.width;
    img.height = spec.height;
    img.rgb.resize(3 * static_cast<size_t>(spec.width) * spec.height);
    if (!in->read_image(0, 0, r, r + 3, OIIO::TypeDesc::FLOAT, img.rgb.data()))
        throw Error("cannot read " + path + ": " + in->geterror());
    return img;
}

void write_rgb(const std::string& path, const RgbImage& image) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
    if (!out || !out->open(path, spec) ||
        !out->write_image(OIIO::TypeDesc::FLOAT, image.rgb.data()) || !out->close())
        throw Error("cannot write " + path + ": " + OIIO::geterror());
}

RgbImage film_rgb(const Film& film) {
    return {film.width, film.height, film.rgb()};
}

ImageError image_error(const RgbImage& v, const RgbImage& ref) {
    if (v.width != ref.width || v.height != ref.height || v.rgb.size() != ref.rgb.size())
        throw Error("image sizes differ: " + std::to_string(v.width) + "x" +
                    std::to_string(v.height) + " against a reference of " +
                    std::to_string(ref.width) + "x" + std::to_string(ref.height));
    return tide::image_error(v.rgb, ref.rgb);
}

double image_mean(const RgbImage& image) {
    double s = 0.0;
    for (float x : image.rgb) s += x;
    return image.rgb.empty() ? 0.0 : s / static_cast<double>(image.rgb.size());
}
}  // namespace tide::bench
