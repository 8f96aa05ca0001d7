#include "render/z_test.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/spectrum.h"

namespace tide {
namespace {
constexpr double kVarianceFloor = 1e-4;  // Mitsuba's: keeps flat black pixels testable

glm::dvec3 xyz_at(const std::vector<float>& rgb, size_t i) {
    return linear_srgb_to_xyz(glm::dvec3(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]));
}

ZTest start(size_t values, size_t channels) {
    ZTest t;
    t.channels = channels;
    t.pixels = values / channels;
    t.alpha = 1.0 - std::pow(1.0 - kZTestSignificance, 1.0 / static_cast<double>(t.pixels));
    t.z.resize(values);
    return t;
}

// One value's test: its z into t.z[k], and whether it passes into t.
void test_value(ZTest& t, size_t k, double v, double r, double var, double spp) {
    double z = std::isfinite(v) ? std::abs(v - r) * std::sqrt(spp / std::max(var, kVarianceFloor))
                                : std::numeric_limits<double>::infinity();
    double p = std::erfc(z / std::sqrt(2.0));
    t.z[k] = static_cast<float>(z);
    t.min_p = std::min(t.min_p, p);
    t.passed += p > t.alpha;
}
}  // namespace

ZTest z_test(const std::vector<float>& image, double spp, const std::vector<float>& reference,
             const std::vector<float>& reference_variance) {
    ZTest t = start(image.size(), 3);
    double var_y = 0.0;
    for (size_t i = 0; i < t.pixels; ++i) {
        glm::dvec3 v = xyz_at(image, i), r = xyz_at(reference, i),
                   var = xyz_at(reference_variance, i);
        for (int c = 0; c < 3; ++c) test_value(t, 3 * i + c, v[c], r[c], var[c], spp);
        t.mean_y += v.y;
        t.ref_mean_y += r.y;
        var_y += std::max(var.y, 0.0) / spp;
    }
    if (t.pixels) {
        double n = static_cast<double>(t.pixels);
        t.mean_y /= n;
        t.ref_mean_y /= n;
        t.mean_y_se = std::sqrt(var_y) / n;
    }
    return t;
}

ZTest z_test_layer(const std::vector<float>& image, size_t channels, double spp,
                   const std::vector<float>& reference,
                   const std::vector<float>& reference_variance) {
    ZTest t = start(image.size(), channels);
    for (size_t k = 0; k < image.size(); ++k)
        test_value(t, k, image[k], reference[k], reference_variance[k], spp);
    return t;
}
}  // namespace tide
