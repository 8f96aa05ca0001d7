// Regression renders: every scenes/*.xml at 32x32 against a committed reference in
// tests/references/ (its per-pixel mean and sample variance at kReferenceSpp samples, indices
// [0, kReferenceSpp)). The test renders kTestSpp further samples, [kReferenceSpp, kReferenceSpp +
// kTestSpp), independent of the reference's, and Z-tests the difference of the means as
// Mitsuba 3's test_render does, with the variance of both means (the per-pixel variance pooled
// from both renders, the same under the null hypothesis of an unchanged renderer):
//     z = (m_test - m_ref) / sqrt(s2 (1 / n_test + 1 / n_ref)).
// Tested at every pixel and channel, over 4x4 and 16x16 blocks (means of pixels) and over the
// whole image, so a change too small to see in one pixel but present everywhere fails too;
// all those tests form one family at significance 0.01, Bonferroni-corrected (the block tests
// are not independent of the pixel tests). A negative control scales the Cornell box's albedos
// by 1.05 and must fail.
//
// TIDE_UPDATE_REFERENCES=1 re-renders the references into tests/references/ (commit them).
#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "render/render.h"
#include "test_util.h"

namespace tide {
namespace {
namespace fs = std::filesystem;
constexpr int kSize = 32;
constexpr uint32_t kReferenceSpp = 2048, kTestSpp = 256;
constexpr double kAlpha = 0.01;  // family-wise significance of one scene's comparison

// Per pixel: the mean and the sample variance (n - 1) per channel, and the sample count.
struct Estimate {
    std::vector<double> mean, var;  // 3 per pixel
    double n = 0.0;
};

Estimate estimate(const Film& f, double n) {
    Estimate e;
    e.n = n;
    for (size_t i = 0; i < f.size(); ++i) {
        glm::dvec3 m = f.mean(i), v = f.variance(i);
        for (int c = 0; c < 3; ++c) {
            e.mean.push_back(m[c]);
            e.var.push_back(v[c]);
        }
    }
    return e;
}

RenderOptions options(const Scene& s, uint32_t first, uint32_t spp) {
    RenderOptions o;
    o.width = o.height = kSize;
    o.first_sample = first;
    o.spp = spp;
    if (s.max_depth) o.integrator.max_depth = s.max_depth;
    if (s.rr_depth) o.integrator.rr_depth = s.rr_depth;
    if (s.seed >= 0) o.integrator.seed = static_cast<uint32_t>(s.seed);
    return o;
}

fs::path reference_path(const fs::path& scene) {
    return fs::path(TIDE_REFERENCE_DIR) / (scene.stem().string() + ".exr");
}

// R, G, B: mean; var.R, var.G, var.B: sample variance; tide:reference_spp: the sample count.
void write_reference(const fs::path& path, const Estimate& e, const std::string& scene) {
    OIIO::ImageSpec spec(kSize, kSize, 6, OIIO::TypeDesc::FLOAT);
    spec.channelnames = {"R", "G", "B", "var.R", "var.G", "var.B"};
    spec.attribute("compression", "zip");
    spec.attribute("tide:reference_spp", static_cast<int>(e.n));
    spec.attribute("tide:scene", scene);
    std::vector<float> px;
    for (size_t i = 0; i < e.mean.size() / 3; ++i) {
        for (int c = 0; c < 3; ++c) px.push_back(static_cast<float>(e.mean[3 * i + c]));
        for (int c = 0; c < 3; ++c) px.push_back(static_cast<float>(e.var[3 * i + c]));
    }
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out && out->open(path.string(), spec) &&
                out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close())
        << path;
}

bool read_reference(const fs::path& path, Estimate& e) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) return false;
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width != kSize || spec.height != kSize || spec.nchannels != 6) return false;
    std::vector<float> px(static_cast<size_t>(kSize) * kSize * 6);
    std::vector<int> ch;
    for (const char* name : {"R", "G", "B", "var.R", "var.G", "var.B"})
        ch.push_back(spec.channelindex(name));
    if (!in->read_image(0, 0, 0, 6, OIIO::TypeDesc::FLOAT, px.data())) return false;
    e.n = spec.get_int_attribute("tide:reference_spp", 0);
    for (size_t i = 0; i < px.size() / 6; ++i) {
        for (int c = 0; c < 3; ++c) e.mean.push_back(px[6 * i + ch[c]]);
        for (int c = 0; c < 3; ++c) e.var.push_back(px[6 * i + ch[3 + c]]);
    }
    return e.n > 1.0;
}

struct ZTest {
    double worst_z = 0.0, threshold = 0.0;
    std::string worst;  // where: "pixel (x, y) channel c", "block ...", "image"
    bool failed() const { return worst_z > threshold; }
};

// The Z-tests of the header over blocks of b x b pixels (b = 1: pixels; b = kSize: the image).
ZTest z_test(const Estimate& t, const Estimate& r) {
    const std::vector<int> blocks = {1, 4, 16, kSize};
    double tests = 0.0;
    for (int b : blocks) tests += 3.0 * (kSize / b) * (kSize / b);
    ZTest z;
    z.threshold = test::normal_two_sided_quantile(kAlpha / tests);  // Bonferroni
    for (int b : blocks)
        for (int by = 0; by < kSize; by += b)
            for (int bx = 0; bx < kSize; bx += b)
                for (int c = 0; c < 3; ++c) {
                    double d = 0.0, var = 0.0, k = static_cast<double>(b) * b;
                    for (int y = by; y < by + b; ++y)
                        for (int x = bx; x < bx + b; ++x) {
                            size_t i = 3 * (static_cast<size_t>(y) * kSize + x) + c;
                            double pooled = ((t.n - 1.0) * t.var[i] + (r.n - 1.0) * r.var[i]) /
                                            (t.n + r.n - 2.0);
                            d += (t.mean[i] - r.mean[i]) / k;
                            var += pooled * (1.0 / t.n + 1.0 / r.n) / (k * k);
                        }
                    // The reference is stored as float: allow its rounding.
                    double scale = 1e-6 * std::fabs(d) + 1e-12;
                    double zv = std::fabs(d) / std::sqrt(var + scale * scale);
                    if (zv > z.worst_z) {
                        z.worst_z = zv;
                        z.worst = b == kSize
                                      ? "image"
                                      : (b == 1 ? "pixel ("
                                                : std::to_string(b) + "x" + std::to_string(b) +
                                                      " block at (") +
                                            std::to_string(bx) + ", " + std::to_string(by) + ")";
                        z.worst += " channel " + std::string(1, "RGB"[c]);
                    }
                }
    return z;
}

std::vector<fs::path> scene_files() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(TIDE_SCENE_DIR))
        if (e.path().extension() == ".xml") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

bool updating() {
    const char* u = std::getenv("TIDE_UPDATE_REFERENCES");
    return u && std::string(u) == "1";
}

class References : public ::testing::TestWithParam<std::string> {};

TEST_P(References, RenderMatchesTheReference) {
    fs::path file = fs::path(TIDE_SCENE_DIR) / GetParam();
    Scene s = load_scene(file.string());
    DeviceInfo dev = test::device();
    fs::path ref_path = reference_path(file);
    if (updating()) {
        RenderResult ref = render(s, dev, options(s, 0, kReferenceSpp));
        write_reference(ref_path, estimate(ref.film, kReferenceSpp), file.filename().string());
    }
    Estimate ref;
    ASSERT_TRUE(read_reference(ref_path, ref))
        << ref_path << " is missing or unreadable: run the test with TIDE_UPDATE_REFERENCES=1";
    RenderResult r = render(s, dev, options(s, static_cast<uint32_t>(ref.n), kTestSpp));
    ZTest z = z_test(estimate(r.film, kTestSpp), ref);
    EXPECT_FALSE(z.failed()) << "largest |z| " << z.worst_z << " at " << z.worst << " exceeds "
                             << z.threshold << " (family-wise significance " << kAlpha << ")";
    std::printf("largest |z| %.3g at %s; threshold %.3g\n", z.worst_z, z.worst.c_str(),
                z.threshold);
}

INSTANTIATE_TEST_SUITE_P(Scenes, References,
                         ::testing::Values("cornell-box.xml", "env-lit.xml", "furnace.xml",
                                           "gallery.xml", "many-lights.xml", "ply-demo.xml",
                                           "textured.xml", "veach-mis.xml"),
                         [](const auto& info) {
                             std::string n = fs::path(info.param).stem().string();
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

// Every scene of the library has its reference test above.
TEST(ReferencesList, CoversEveryXmlScene) {
    EXPECT_EQ(scene_files().size(), 8u) << "add the new scene to INSTANTIATE_TEST_SUITE_P";
}

// Negative controls: the Cornell box with one material's albedo scaled by 1.05 (each diffuse
// material in turn: the white walls, floor and ceiling, the green wall, the red wall, the
// boxes) must fail.
TEST(ReferencesNegativeControl, OneAlbedoTimes105Fails) {
    fs::path file = fs::path(TIDE_SCENE_DIR) / "cornell-box.xml";
    const Scene original = load_scene(file.string());
    Estimate ref;
    ASSERT_TRUE(read_reference(reference_path(file), ref));
    int tried = 0;
    for (size_t m = 0; m < original.materials.size(); ++m) {
        // The light's own albedo hardly shows (it faces the floor, lit by bounced light only).
        const SceneMaterial& mat = original.materials[m];
        if (glm::length(mat.albedo) == 0.0f || glm::length(mat.emission) > 0.0f) continue;
        Scene s = original;
        s.materials[m].albedo *= 1.05f;
        RenderResult r =
            render(s, test::device(), options(s, static_cast<uint32_t>(ref.n), kTestSpp));
        ZTest z = z_test(estimate(r.film, kTestSpp), ref);
        EXPECT_TRUE(z.failed()) << "material " << m << " (" << s.materials[m].name
                                << "): largest |z| " << z.worst_z << " at " << z.worst
                                << ", threshold " << z.threshold;
        std::printf("material %zu (%s) albedo x 1.05: largest |z| %.3g at %s; threshold %.3g\n", m,
                    s.materials[m].name.c_str(), z.worst_z, z.worst.c_str(), z.threshold);
        ++tried;
    }
    EXPECT_GE(tried, 4);
}
}  // namespace
}  // namespace tide
