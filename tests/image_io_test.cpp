// The lossless EXR: every bit of every FilmPixel field survives a write and a read (high
// halves, negative values, the largest values included), beside the float mean and the
// metadata; files without the film channels are refused with a clear error.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <unistd.h>

#include "error.h"
#include "kernels/shared/aov.h"
#include "render/image_io.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
    return fs::temp_directory_path() / ("tide-image-io-" + std::to_string(getpid()) + "-" + name);
}

TEST(ImageIo, ExrKeepsTheExactFilmSums) {
    Film f;
    f.width = 7;
    f.height = 5;
    f.pixels.resize(35);
    std::mt19937_64 rng(42);
    for (FilmPixel& p : f.pixels) {
        long v[8];
        for (long& x : v) x = static_cast<long>(rng());
        std::memcpy(&p, v, sizeof v);
    }
    f.pixels[0].sum_r = std::numeric_limits<long>::max();
    f.pixels[1].sum_g = std::numeric_limits<long>::min();
    f.pixels[2].count = 0;
    f.pixels[3].count = 1;
    fs::path path = temp_file("film.exr");
    write_image(path.string(), f, {{"tide:sample_ranges", "0:35"}, {"tide:seed", "9"}});
    FilmFile g = read_film_file(path.string());
    fs::remove(path);
    ASSERT_EQ(g.film.width, 7);
    ASSERT_EQ(g.film.height, 5);
    ASSERT_EQ(g.film.size(), f.size());
    EXPECT_EQ(std::memcmp(g.film.pixels.data(), f.pixels.data(), f.size() * sizeof(FilmPixel)), 0);
    EXPECT_EQ(metadata_value(g.metadata, "tide:sample_ranges"), "0:35");
    EXPECT_EQ(metadata_value(g.metadata, "tide:seed"), "9");
}

TEST(ImageIo, FloatMeanBesideTheSums) {
    Film f;
    f.width = f.height = 2;
    f.pixels.resize(4);
    f.pixels[3].sum_g = static_cast<long>(3 * TIDE_FILM_SUM_SCALE);  // 2 samples of 1.5
    f.pixels[3].count = 2;
    fs::path path = temp_file("mean.exr");
    write_image(path.string(), f, {});
    auto in = OIIO::ImageInput::open(path.string());
    ASSERT_TRUE(in);
    float px[4][3];
    int g = in->spec().channelindex("G");
    ASSERT_GE(g, 0);
    ASSERT_TRUE(in->read_image(0, 0, g, g + 1, OIIO::TypeDesc::FLOAT, px, 3 * sizeof(float)));
    in->close();
    fs::remove(path);
    EXPECT_FLOAT_EQ(px[3][0], 1.5f);
    EXPECT_FLOAT_EQ(px[0][0], 0.0f);
}

// Channel `channel` of pixel `pixel` (of the first four) of an image file; NaN when it lacks it.
float read_channel(const fs::path& path, const std::string& channel, int pixel) {
    auto in = OIIO::ImageInput::open(path.string());
    EXPECT_TRUE(in);
    int c = in->spec().channelindex(channel);
    if (c < 0) return std::numeric_limits<float>::quiet_NaN();
    float px[4];
    EXPECT_TRUE(in->read_image(0, 0, c, c + 1, OIIO::TypeDesc::FLOAT, px));
    return px[pixel];
}

// Mitsuba's moment integrator (tide:moment): the layers NAME (the mean) and m2_NAME (the mean
// squared radiance) beside the root image, made from the same sums; no layers without it.
TEST(ImageIo, MomentLayersHoldTheFirstAndSecondMoments) {
    Film f;
    f.width = f.height = 2;
    f.pixels.resize(4);
    // Pixel 1: samples 1 and 3 in blue: mean 2, second moment (1 + 9) / 2 = 5.
    f.pixels[1].sum_b = static_cast<long>(4 * TIDE_FILM_SUM_SCALE);
    f.pixels[1].sq_b = static_cast<long>(10 * TIDE_FILM_SQ_SCALE);
    f.pixels[1].count = 2;
    fs::path path = temp_file("moment.exr");
    write_image(path.string(), f, {{"tide:moment", "nested"}});
    EXPECT_FLOAT_EQ(read_channel(path, "B", 1), 2.0f);
    EXPECT_FLOAT_EQ(read_channel(path, "nested.B", 1), 2.0f);
    EXPECT_FLOAT_EQ(read_channel(path, "m2_nested.B", 1), 5.0f);
    EXPECT_FLOAT_EQ(read_channel(path, "m2_nested.R", 1), 0.0f);
    EXPECT_FLOAT_EQ(read_channel(path, "m2_nested.B", 0), 0.0f);  // no samples
    // The sums are still there: the file merges and resumes as any other.
    FilmFile g = read_film_file(path.string());
    EXPECT_EQ(std::memcmp(g.film.pixels.data(), f.pixels.data(), f.size() * sizeof(FilmPixel)), 0);
    EXPECT_EQ(metadata_value(g.metadata, "tide:moment"), "nested");
    write_image(path.string(), f, {});
    EXPECT_TRUE(std::isnan(read_channel(path, "m2_nested.B", 1)));
    fs::remove(path);
}

// Mitsuba's aov integrator (tide:aov, tide:aov_image, tide:aov_alpha): the nested
// integrator's layer NAME.R, G, B, A and the aovs string's layers with Mitsuba's channel names,
// each the mean of its AOV sums; the sums themselves survive a write and a read.
TEST(ImageIo, AovLayersHoldTheMeansOfTheAovSums) {
    Film f;
    f.width = f.height = 2;
    f.pixels.resize(4);
    f.aov.assign(4 * TIDE_AOV_CHANNELS, 0);
    // Pixel 2: two samples, one hit at depth 3 on shape 2, triangle 7, and a miss.
    f.pixels[2].count = 2;
    f.pixels[2].sum_g = static_cast<long>(TIDE_FILM_SUM_SCALE);
    int64_t* a = &f.aov[2 * TIDE_AOV_CHANNELS];
    a[TIDE_AOV_DEPTH] = static_cast<int64_t>(3 * TIDE_FILM_SUM_SCALE);
    a[TIDE_AOV_POSITION + 2] = static_cast<int64_t>(-1 * TIDE_FILM_SUM_SCALE);
    a[TIDE_AOV_UV + 1] = static_cast<int64_t>(0.5 * TIDE_FILM_SUM_SCALE);
    a[TIDE_AOV_ALBEDO] = static_cast<int64_t>(0.25 * TIDE_FILM_SUM_SCALE);
    a[TIDE_AOV_SHAPE] = 2;
    a[TIDE_AOV_PRIM] = 7;
    a[TIDE_AOV_HIT] = 1;
    a[TIDE_AOV_HIT - 1] = int64_t(1) << 40;  // the high word too
    fs::path path = temp_file("aov.exr");
    const Metadata md = {{"tide:aov", "dd:depth,p:position,t:uv,alb:albedo,si:shape_index"},
                         {"tide:aov_image", "img"},
                         {"tide:aov_alpha", "hits"}};
    write_image(path.string(), f, md);
    EXPECT_FLOAT_EQ(read_channel(path, "dd.T", 2), 1.5f);
    EXPECT_FLOAT_EQ(read_channel(path, "p.Z", 2), -0.5f);
    EXPECT_FLOAT_EQ(read_channel(path, "t.V", 2), 0.25f);
    EXPECT_FLOAT_EQ(read_channel(path, "alb.R", 2), 0.125f);
    EXPECT_FLOAT_EQ(read_channel(path, "si.I", 2), 1.0f);
    EXPECT_FLOAT_EQ(read_channel(path, "img.G", 2), 0.5f);
    EXPECT_FLOAT_EQ(read_channel(path, "img.A", 2), 0.5f);   // one sample of two hit
    EXPECT_FLOAT_EQ(read_channel(path, "dd.T", 0), 0.0f);    // no samples
    EXPECT_TRUE(std::isnan(read_channel(path, "pi.I", 2)));  // not asked for
    FilmFile g = read_film_file(path.string());
    EXPECT_EQ(g.film.aov, f.aov);
    EXPECT_EQ(metadata_value(g.metadata, "tide:aov_image"), "img");
    write_image(path.string(), f,
                {{"tide:aov", ""}, {"tide:aov_image", "img"}, {"tide:aov_alpha", "one"}});
    EXPECT_FLOAT_EQ(read_channel(path, "img.A", 2), 1.0f);  // a visible environment
    fs::remove(path);
}

TEST(ImageIo, FilesWithoutSumsAreRefused) {
    fs::path path = temp_file("plain.exr");
    {
        OIIO::ImageSpec spec(2, 2, 3, OIIO::TypeDesc::FLOAT);
        auto out = OIIO::ImageOutput::create(path.string());
        float px[12] = {};
        ASSERT_TRUE(out && out->open(path.string(), spec) &&
                    out->write_image(OIIO::TypeDesc::FLOAT, px) && out->close());
    }
    try {
        read_film_file(path.string());
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no exact film sums"), std::string::npos) << e.what();
    }
    fs::remove(path);
    EXPECT_THROW(read_film_file(temp_file("missing.exr").string()), Error);
}
}  // namespace
}  // namespace tide
