#include "render/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <functional>
#include <unistd.h>

#include "error.h"
#include "kernels/shared/aov.h"
#include "scene/scene.h"

namespace tide {
namespace {
float srgb_encode(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// The FilmPixel fields in declaration order, as the film.* channels name them.
constexpr std::array<const char*, 8> kFilmFields = {"sum_r", "sum_g", "sum_b", "sq_r",
                                                    "sq_g",  "sq_b",  "count", "clamped"};
static_assert(sizeof(FilmPixel) == kFilmFields.size() * sizeof(int64_t),
              "FilmPixel is 8 64-bit fields");

int64_t field(const FilmPixel& p, size_t f) {
    int64_t v[8];
    std::memcpy(v, &p, sizeof v);
    return v[f];
}

std::string channel_name(size_t f, bool hi) {
    return std::string("film.") + kFilmFields[f] + (hi ? ".hi" : ".lo");
}

// The lossless AOV sums (Film::aov): film.aov<k>.lo / .hi.
std::string aov_channel_name(size_t k, bool hi) {
    return "film.aov" + std::to_string(k) + (hi ? ".hi" : ".lo");
}

// Each aov type's channels' names, as Mitsuba's (their place in the AOV sums:
// aov_first_channel, host/scene/scene.h).
struct AovLayout {
    const char* type;
    const char* channels;
};
constexpr AovLayout kAovLayouts[] = {{"albedo", "RGB"}, {"depth", "T"},        {"position", "XYZ"},
                                     {"uv", "UV"},      {"geo_normal", "XYZ"}, {"sh_normal", "XYZ"},
                                     {"dp_du", "XYZ"},  {"dp_dv", "XYZ"},      {"duv_dx", "UV"},
                                     {"duv_dy", "UV"},  {"shape_index", "I"},  {"prim_index", "I"}};

// One EXR channel: its name, its format (FLOAT or UINT32) and its 4-byte word at each pixel.
struct ExrChannel {
    std::string name;
    OIIO::TypeDesc format;
    std::function<uint32_t(size_t)> word;
};

uint32_t float_word(double v) {
    float f = static_cast<float>(v);
    uint32_t w;
    std::memcpy(&w, &f, sizeof w);
    return w;
}

// Mitsuba's aov integrator (tide:aov, its aovs string; tide:aov_image, the nested integrator's
// name; tide:aov_alpha, "one" or "hits"): the nested integrator's layer NAME.R, G, B, A, the
// layers of the aovs string, and the AOV sums losslessly.
void aov_channels(const Film& film, const Metadata& md, std::vector<ExrChannel>& ch) {
    auto value = [&film](uint32_t c) {
        return [&film, c](size_t i) { return float_word(film.aov_mean(i, c)); };
    };
    const std::string image = metadata_value(md, "tide:aov_image");
    if (!image.empty()) {
        for (int c = 0; c < 3; ++c)
            ch.push_back({image + "." + "RGB"[c], OIIO::TypeDesc::FLOAT,
                          [&film, c](size_t i) { return float_word(film.mean(i)[c]); }});
        if (metadata_value(md, "tide:aov_alpha") == "one")
            ch.push_back(
                {image + ".A", OIIO::TypeDesc::FLOAT, [](size_t) { return float_word(1); }});
        else
            ch.push_back({image + ".A", OIIO::TypeDesc::FLOAT, value(TIDE_AOV_HIT)});
    }
    const std::vector<AovLayer> layers = parse_aov_spec(metadata_value(md, "tide:aov"));
    for (const AovLayer& l : layers)
        for (const AovLayout& a : kAovLayouts)
            if (l.type == a.type) {
                const uint32_t first = static_cast<uint32_t>(aov_first_channel(layers, l.type));
                for (uint32_t c = 0; a.channels[c]; ++c)
                    ch.push_back(
                        {l.name + "." + a.channels[c], OIIO::TypeDesc::FLOAT, value(first + c)});
            }
    for (size_t k = 0; k < TIDE_AOV_CHANNELS; ++k)
        for (bool hi : {false, true})
            ch.push_back(
                {aov_channel_name(k, hi), OIIO::TypeDesc::UINT32, [&film, k, hi](size_t i) {
                     uint64_t v = static_cast<uint64_t>(film.aov[i * TIDE_AOV_CHANNELS + k]);
                     return static_cast<uint32_t>(hi ? v >> 32 : v);
                 }});
}

// R, G, B (the mean) as FLOAT, the lossless film channels as UINT32, and the layers the scene's
// integrator adds: with Mitsuba's moment integrator (tide:moment, the nested integrator's name)
// NAME.R, G, B (the mean) and m2_NAME.R, G, B (the mean squared radiance).
std::vector<ExrChannel> exr_channels(const Film& film, const Metadata& md) {
    std::vector<ExrChannel> ch;
    auto rgb_layer = [&](const std::string& prefix, glm::dvec3 (Film::*value)(size_t) const) {
        for (int c = 0; c < 3; ++c)
            ch.push_back({prefix + "RGB"[c], OIIO::TypeDesc::FLOAT,
                          [&film, value, c](size_t i) { return float_word((film.*value)(i)[c]); }});
    };
    rgb_layer("", &Film::mean);
    for (size_t f = 0; f < kFilmFields.size(); ++f)
        for (bool hi : {false, true})
            ch.push_back({channel_name(f, hi), OIIO::TypeDesc::UINT32, [&film, f, hi](size_t i) {
                              uint64_t v = static_cast<uint64_t>(field(film.pixels[i], f));
                              return static_cast<uint32_t>(hi ? v >> 32 : v);
                          }});
    const std::string moment = metadata_value(md, "tide:moment");
    if (!moment.empty()) {
        rgb_layer(moment + ".", &Film::mean);
        rgb_layer("m2_" + moment + ".", &Film::second_moment);
    }
    if (!film.aov.empty()) aov_channels(film, md, ch);
    return ch;
}

// The channels' words pixel after pixel, their names and formats set in spec.
std::vector<uint32_t> exr_pixels(const Film& film, const Metadata& md, OIIO::ImageSpec& spec) {
    const std::vector<ExrChannel> ch = exr_channels(film, md);
    spec.channelnames.clear();
    spec.channelformats.clear();
    for (const ExrChannel& c : ch) {
        spec.channelnames.push_back(c.name);
        spec.channelformats.push_back(c.format);
    }
    spec.nchannels = static_cast<int>(ch.size());
    std::vector<uint32_t> words(film.size() * ch.size());
    for (size_t i = 0; i < film.size(); ++i)
        for (size_t c = 0; c < ch.size(); ++c) words[i * ch.size() + c] = ch[c].word(i);
    return words;
}
}  // namespace

std::string metadata_value(const Metadata& md, const std::string& key) {
    for (const auto& [k, v] : md)
        if (k == key) return v;
    return "";
}

std::string temporary_image_path(const std::string& path) {
    std::filesystem::path target(path);
    // Same extension for the temporary file, so OpenImageIO picks the same format.
    return (target.parent_path() / ("." + target.stem().string() + ".tmp" +
                                    std::to_string(getpid()) + target.extension().string()))
        .string();
}

std::string image_output_problem(const std::string& path) {
    namespace fs = std::filesystem;
    if (path.empty()) return "an empty file name";
    const fs::path target(path);
    const std::string tmp = temporary_image_path(path);
    std::error_code ec;
    if (fs::is_directory(target, ec)) return "it is a directory";
    const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    if (!fs::exists(dir, ec)) return "no such directory " + dir.string();
    if (!fs::is_directory(dir, ec)) return dir.string() + " is not a directory";
    // The writer write_image would ask for; create() only looks it up (no file is opened).
    if (!OIIO::ImageOutput::create(tmp)) {
        OIIO::geterror();  // clear OpenImageIO's message: the one below says it plainly
        std::string ext = target.extension().string();
        return ext.empty() ? "no extension to choose an image format by"
                           : "OpenImageIO has no writer for '" + ext + "' files";
    }
    // The temporary file of the atomic write, created and removed again.
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0) {
        int err = errno;
        // Left by an earlier process of the same id: write_image replaces it, if it may.
        if (err == EEXIST && ::access(dir.c_str(), W_OK) == 0) return "";
        return "cannot create a file in " + dir.string() + ": " + std::strerror(err);
    }
    ::close(fd);
    ::unlink(tmp.c_str());
    return "";
}

void write_image(const std::string& path, const Film& film, const Metadata& metadata) {
    namespace fs = std::filesystem;
    fs::path target(path);
    fs::path tmp = temporary_image_path(path);
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw Error(path + ": no image format for this extension (" + OIIO::geterror() + ")");
    std::string ext = target.extension().string();
    bool is_float = ext == ".exr" || ext == ".hdr" || ext == ".pfm";
    bool lossless = ext == ".exr";
    OIIO::ImageSpec spec(film.width, film.height, 3,
                         is_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    for (const auto& [k, v] : metadata) spec.attribute(k, v);
    std::vector<float> rgb;
    std::vector<uint32_t> exr;
    const void* data = nullptr;
    OIIO::TypeDesc format = OIIO::TypeDesc::FLOAT;
    if (lossless) {
        spec.attribute("oiio:ColorSpace", "Linear");
        spec.attribute("compression", "zip");
        exr = exr_pixels(film, metadata, spec);
        data = exr.data();
        format = OIIO::TypeDesc::UNKNOWN;  // the per-channel formats of spec.channelformats
    } else {
        rgb = film.rgb();
        if (!is_float) {
            for (float& v : rgb) v = srgb_encode(v);
            spec.attribute("oiio:ColorSpace", "sRGB");
        } else {
            spec.attribute("oiio:ColorSpace", "Linear");
        }
        data = rgb.data();
    }
    bool ok = out->open(tmp.string(), spec) && out->write_image(format, data) && out->close();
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

FilmFile read_film_file(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(path + ": cannot read image (" + OIIO::geterror() + ")");
    const OIIO::ImageSpec& spec = in->spec();
    FilmFile f;
    f.film.width = spec.width;
    f.film.height = spec.height;
    for (const OIIO::ParamValue& p : spec.extra_attribs) {
        std::string name = p.name().string();
        if (name.rfind("tide:", 0) == 0) f.metadata.emplace_back(name, p.get_string());
    }
    // Byte offset of each channel in a native pixel, and where each film half sits.
    std::vector<size_t> offset(spec.nchannels + 1, 0);
    for (int c = 0; c < spec.nchannels; ++c)
        offset[c + 1] = offset[c] + spec.channelformat(c).size();
    std::vector<int> channel(2 * kFilmFields.size(), -1);
    for (size_t h = 0; h < channel.size(); ++h) {
        channel[h] = spec.channelindex(channel_name(h / 2, h % 2 == 1));
        if (channel[h] < 0 || spec.channelformat(channel[h]) != OIIO::TypeDesc::UINT32)
            throw Error(path + ": no exact film sums (channel " + channel_name(h / 2, h % 2) +
                        "); only EXR files written by tide render can be merged or resumed");
    }
    const size_t npix = static_cast<size_t>(spec.width) * spec.height;
    std::vector<unsigned char> raw(npix * offset[spec.nchannels]);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UNKNOWN, raw.data()))
        throw Error(path + ": cannot read image: " + in->geterror());
    f.film.pixels.resize(npix);
    for (size_t i = 0; i < npix; ++i) {
        const unsigned char* p = raw.data() + i * offset[spec.nchannels];
        int64_t v[kFilmFields.size()];
        for (size_t k = 0; k < kFilmFields.size(); ++k) {
            uint32_t lo, hi;
            std::memcpy(&lo, p + offset[channel[2 * k]], 4);
            std::memcpy(&hi, p + offset[channel[2 * k + 1]], 4);
            v[k] = static_cast<int64_t>((static_cast<uint64_t>(hi) << 32) | lo);
        }
        std::memcpy(&f.film.pixels[i], v, sizeof v);
    }
    // The AOV sums, where the file has them (Mitsuba's aov integrator).
    if (spec.channelindex(aov_channel_name(0, false)) < 0) return f;
    f.film.aov.resize(npix * TIDE_AOV_CHANNELS);
    for (size_t k = 0; k < TIDE_AOV_CHANNELS; ++k) {
        int lo = spec.channelindex(aov_channel_name(k, false)),
            hi = spec.channelindex(aov_channel_name(k, true));
        if (lo < 0 || hi < 0)
            throw Error(path + ": incomplete AOV sums (" + aov_channel_name(k, lo >= 0) + ")");
        for (size_t i = 0; i < npix; ++i) {
            const unsigned char* p = raw.data() + i * offset[spec.nchannels];
            uint32_t wl, wh;
            std::memcpy(&wl, p + offset[lo], 4);
            std::memcpy(&wh, p + offset[hi], 4);
            f.film.aov[i * TIDE_AOV_CHANNELS + k] =
                static_cast<int64_t>((static_cast<uint64_t>(wh) << 32) | wl);
        }
    }
    return f;
}
}  // namespace tide
