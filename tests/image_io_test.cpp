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
    auto read = [](const fs::path& path, const std::string& channel, int pixel) {
        auto in = OIIO::ImageInput::open(path.string());
        EXPECT_TRUE(in);
        int c = in->spec().channelindex(channel);
        if (c < 0) return std::numeric_limits<float>::quiet_NaN();
        float px[4];
        EXPECT_TRUE(in->read_image(0, 0, c, c + 1, OIIO::TypeDesc::FLOAT, px));
        return px[pixel];
    };
    fs::path path = temp_file("moment.exr");
    write_image(path.string(), f, {{"tide:moment", "nested"}});
    EXPECT_FLOAT_EQ(read(path, "B", 1), 2.0f);
    EXPECT_FLOAT_EQ(read(path, "nested.B", 1), 2.0f);
    EXPECT_FLOAT_EQ(read(path, "m2_nested.B", 1), 5.0f);
    EXPECT_FLOAT_EQ(read(path, "m2_nested.R", 1), 0.0f);
    EXPECT_FLOAT_EQ(read(path, "m2_nested.B", 0), 0.0f);  // no samples
    // The sums are still there: the file merges and resumes as any other.
    FilmFile g = read_film_file(path.string());
    EXPECT_EQ(std::memcmp(g.film.pixels.data(), f.pixels.data(), f.size() * sizeof(FilmPixel)), 0);
    EXPECT_EQ(metadata_value(g.metadata, "tide:moment"), "nested");
    write_image(path.string(), f, {});
    EXPECT_TRUE(std::isnan(read(path, "m2_nested.B", 1)));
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
