// Mitsuba 3's render test (docs/numerics.md, "Mitsuba's render test"): an image rendered at
// `spp` samples per pixel against a reference mean and the reference's per-sample variance,
// both linear sRGB, compared in CIE XYZ. Per pixel and channel
//   z = |mean - ref| * sqrt(spp / max(ref_var, 1e-4)),  p = erfc(z / sqrt 2)  (two-sided),
// a value passes when p > alpha, alpha = 1 - (1 - 0.01)^(1 / pixels) (Sidak's correction over
// the pixels), and the image passes when at least 99.75% of its pixel channels pass.
#pragma once
#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

namespace tide {
constexpr double kZTestSignificance = 0.01;
constexpr double kZTestPassFraction = 0.9975;

struct ZTest {
    size_t pixels = 0, passed = 0;  // passed: pixel channels with p > alpha
    size_t channels = 3;            // per pixel
    double alpha = 0.0, min_p = 1.0;
    // Mean luminance (Y) over the pixels of the image and of the reference, and the standard
    // error of the image's mean from the reference's variance at `spp`.
    double mean_y = 0.0, ref_mean_y = 0.0, mean_y_se = 0.0;
    std::vector<float> z;  // per pixel: z of X, Y, Z (infinity for a non-finite value)

    double fraction() const {
        return pixels ? static_cast<double>(passed) / static_cast<double>(channels * pixels) : 0.0;
    }
    bool pass() const { return fraction() >= kZTestPassFraction; }
};

// RGB triples, equal counts (the caller checks sizes); spp > 0.
ZTest z_test(const std::vector<float>& image, double spp, const std::vector<float>& reference,
             const std::vector<float>& reference_variance);
// The same test on an EXR layer of `channels` values per pixel (an aov integrator's depth,
// normals, ...), each channel as it is: no colour space; the mean Y fields stay 0.
ZTest z_test_layer(const std::vector<float>& image, size_t channels, double spp,
                   const std::vector<float>& reference,
                   const std::vector<float>& reference_variance);
}  // namespace tide
