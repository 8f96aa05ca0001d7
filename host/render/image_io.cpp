#include "render/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "error.h"

namespace tide {
namespace {
float srgb_encode(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}
}  // namespace

void write_image(const std::string& path, const Film& film, const Metadata& metadata) {
    namespace fs = std::filesystem;
    fs::path target(path);
    // Same extension for the temporary file, so OpenImageIO picks the same format.
    fs::path tmp = target.parent_path() / ("." + target.stem().string() + ".tmp" +
                                           std::to_string(getpid()) + target.extension().string());
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw Error(path + ": no image format for this extension (" + OIIO::geterror() + ")");
    std::string ext = target.extension().string();
    bool is_float = ext == ".exr" || ext == ".hdr" || ext == ".pfm";
    OIIO::ImageSpec spec(film.width, film.height, 3,
                         is_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    for (const auto& [k, v] : metadata) spec.attribute(k, v);
    std::vector<float> rgb = film.rgb();
    if (!is_float) {
        for (float& v : rgb) v = srgb_encode(v);
        spec.attribute("oiio:ColorSpace", "sRGB");
    } else {
        spec.attribute("oiio:ColorSpace", "Linear");
    }
    bool ok = out->open(tmp.string(), spec) &&
              out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) && out->close();
    if (!ok) {
        std::string err = out->geterror();
        std::error_code ec;
        fs::remove(tmp, ec);
        throw Error(path + ": cannot write image: " + err);
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(path + ": cannot move the finished image into place: " + ec.message());
    }
}

}  // namespace tide
