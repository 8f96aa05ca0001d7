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
// The cases are listed from scenes/ and tests/references/ (a scene without a reference, or a
// reference without a scene, fails), and ReferencesList checks the two directories against
// each other at run time.
//
// TIDE_UPDATE_REFERENCES=1 re-renders the references into tests/references/ (commit them).
#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "render/render.h"
#include "test_util.h"

namespace tide {
namespace {
namespace fs = std::filesystem;
constexpr int kSize = 32;
// 1024 test samples: at 256 a caustic pixel of the gallery (a few large samples in a pixel of
// small ones) fell outside the normal approximation (|z| 4.99 against 4.67) from one seed.
constexpr uint32_t kReferenceSpp = 2048, kTestSpp = 1024;
constexpr double kAlpha = 0.01;  // family-wise significance of one scene's comparison
constexpr double kSquareQuantum = 1.0 / TIDE_FILM_SQ_SCALE;  // of a sample's squared radiance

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
                            // The film's squares are fixed point: a variance below one quantum
                            // of them is not resolved (a near-constant sky pixel can read 0).
                            double pooled = ((t.n - 1.0) * t.var[i] + (r.n - 1.0) * r.var[i]) /
                                            (t.n + r.n - 2.0);
                            pooled = std::max(pooled, kSquareQuantum);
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

// The library's scenes (scenes/*.xml; scenes/hard/ has its own expected answers in
// tests/hard_test.cpp) and the references (tests/references/*.exr), by stem.
std::set<std::string> stems(const fs::path& dir, const std::string& extension) {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() == extension)
            out.insert(e.path().stem().string());
    return out;
}

// scenes/*.xml that have no reference, each with the reason (none at present). A scene listed
// here must exist and have no reference (ReferencesList checks both).
using Exclusions = std::map<std::string, std::string>;
const Exclusions kNoReference = {};

// The cases: every scene and every reference, listed at run time (a scene without a reference
// and a reference without a scene each get a case, which fails), less kNoReference.
std::vector<std::string> reference_cases() {
    std::set<std::string> all = stems(TIDE_SCENE_DIR, ".xml");
    for (const std::string& r : stems(TIDE_REFERENCE_DIR, ".exr")) all.insert(r);
    for (const auto& [stem, why] : kNoReference) all.erase(stem);
    return {all.begin(), all.end()};
}

// What does not match between a scene and a reference directory, one line each: a scene with
// neither a reference nor an exclusion, a reference without its scene or naming another
// (tide:scene), an exclusion without a reason, of no scene, or of a scene that has a reference.
std::vector<std::string> list_problems(const fs::path& scene_dir, const fs::path& ref_dir,
                                       const Exclusions& no_reference) {
    std::vector<std::string> out;
    std::set<std::string> scenes = stems(scene_dir, ".xml"), refs = stems(ref_dir, ".exr");
    for (const std::string& s : scenes)
        if (!refs.count(s) && !no_reference.count(s))
            out.push_back(s +
                          ".xml has no reference: run TIDE_UPDATE_REFERENCES=1 "
                          "build/tests/tide_tests --gtest_filter='*References*' (or list "
                          "it in kNoReference with the reason)");
    for (const std::string& r : refs) {
        if (!scenes.count(r)) out.push_back(r + ".exr has no scene " + r + ".xml");
        auto in = OIIO::ImageInput::open((ref_dir / (r + ".exr")).string());
        std::string named = in ? in->spec().get_string_attribute("tide:scene") : "";
        if (named != r + ".xml")
            out.push_back(r + ".exr was rendered from \"" + named + "\", not " + r + ".xml");
    }
    for (const auto& [s, why] : no_reference) {
        if (why.empty()) out.push_back(s + ": its exclusion gives no reason");
        if (!scenes.count(s)) out.push_back(s + " is excluded but is not a scene");
        if (refs.count(s)) out.push_back(s + " is excluded but has a reference");
    }
    return out;
}

bool updating() {
    const char* u = std::getenv("TIDE_UPDATE_REFERENCES");
    return u && std::string(u) == "1";
}

class References : public ::testing::TestWithParam<std::string> {};

TEST_P(References, RenderMatchesTheReference) {
    fs::path file = fs::path(TIDE_SCENE_DIR) / (GetParam() + ".xml");
    fs::path ref_path = reference_path(file);
    ASSERT_TRUE(fs::is_regular_file(file))
        << ref_path << " is a reference without a scene: " << file
        << " does not exist (delete the reference, or restore the scene)";
    Scene s = load_scene(file.string());
    DeviceInfo dev = test::device();
    if (updating()) {
        RenderResult ref = render(s, dev, options(s, 0, kReferenceSpp));
        write_reference(ref_path, estimate(ref.film, kReferenceSpp), file.filename().string());
    }
    Estimate ref;
    ASSERT_TRUE(read_reference(ref_path, ref))
        << ref_path << " is missing or unreadable: run the test with TIDE_UPDATE_REFERENCES=1, "
        << "or list the scene in kNoReference with the reason";
    RenderResult r = render(s, dev, options(s, static_cast<uint32_t>(ref.n), kTestSpp));
    ZTest z = z_test(estimate(r.film, kTestSpp), ref);
    EXPECT_FALSE(z.failed()) << "largest |z| " << z.worst_z << " at " << z.worst << " exceeds "
                             << z.threshold << " (family-wise significance " << kAlpha << ")";
    std::printf("largest |z| %.3g at %s; threshold %.3g\n", z.worst_z, z.worst.c_str(),
                z.threshold);
}

INSTANTIATE_TEST_SUITE_P(Scenes, References, ::testing::ValuesIn(reference_cases()),
                         [](const auto& info) {
                             std::string n = info.param;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

// Both ways, at run time (CTest registers the cases above when tide_tests is built, so a scene
// or a reference added since is seen here first).
TEST(ReferencesList, EveryXmlSceneHasAReferenceAndEveryReferenceAScene) {
    EXPECT_GE(stems(TIDE_SCENE_DIR, ".xml").size(), 8u) << TIDE_SCENE_DIR << " lost its scenes";
    for (const std::string& p : list_problems(TIDE_SCENE_DIR, TIDE_REFERENCE_DIR, kNoReference))
        ADD_FAILURE() << p;
}

// Control: three scenes with their references (copies), then a scene added, a reference
// renamed (an orphan naming another scene) and two bad exclusions: the same check reports
// each of them.
TEST(ReferencesList, ReportsOrphansAndMissingReferences) {
    // Per process: other checkouts may run this test at the same time.
    fs::path dir = fs::path(::testing::TempDir()) /
                   ("tide-references-list-" + std::to_string(static_cast<long>(getpid())));
    fs::remove_all(dir);
    fs::create_directories(dir / "scenes");
    fs::create_directories(dir / "references");
    for (const std::string s : {"cornell-box", "furnace", "gallery"}) {
        std::ofstream(dir / "scenes" / (s + ".xml")) << "<scene/>";
        fs::copy_file(fs::path(TIDE_REFERENCE_DIR) / (s + ".exr"),
                      dir / "references" / (s + ".exr"));
    }
    EXPECT_TRUE(list_problems(dir / "scenes", dir / "references", {}).empty());
    std::ofstream(dir / "scenes" / "new-scene.xml") << "<scene/>";
    fs::rename(dir / "references" / "furnace.exr", dir / "references" / "old-scene.exr");
    std::vector<std::string> p =
        list_problems(dir / "scenes", dir / "references", {{"gone", "a reason"}, {"gallery", ""}});
    auto reported = [&](const std::string& start) {
        return std::count_if(p.begin(), p.end(),
                             [&](const std::string& l) { return l.rfind(start, 0) == 0; });
    };
    EXPECT_EQ(reported("new-scene.xml has no reference"), 1);
    EXPECT_EQ(reported("furnace.xml has no reference"), 1);
    EXPECT_EQ(reported("old-scene.exr has no scene"), 1);
    EXPECT_EQ(reported("old-scene.exr was rendered from \"furnace.xml\""), 1);
    EXPECT_EQ(reported("gone is excluded but is not a scene"), 1);
    EXPECT_EQ(reported("gallery: its exclusion gives no reason"), 1);
    EXPECT_EQ(reported("gallery is excluded but has a reference"), 1);
    EXPECT_EQ(p.size(), 7u) << ::testing::PrintToString(p);
    fs::remove_all(dir);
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
