#include "scene/spectrum.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "error.h"
#include "scene/cie_data.h"

namespace tide {
namespace {
// Mitsuba 3's normalizations: the CIE curves scaled by 1 / 106.75... (so a unit spectrum has
// luminance 1 by its reckoning), and D65 by 1 / 98.997... (so D65 has luminance 1).
constexpr double kYNormalization = 1.0 / 106.7502593994140625;
constexpr double kD65Normalization = 1.0 / 98.99741751876255;

// Linear interpolation in the 5 nm table, for lambda in [360, 830].
CieRow cie_at(double lambda) {
    double t = (lambda - kCieFirstNm) * ((kCieSamples - 1) / (kCieLastNm - kCieFirstNm));
    int i = std::clamp(static_cast<int>(t), 0, kCieSamples - 2);
    double w = t - i;
    const CieRow &a = kCieTable[i], &b = kCieTable[i + 1];
    auto mix = [&](double u, double v) { return (1.0 - w) * u + w * v; };
    return {lambda, mix(a.x, b.x), mix(a.y, b.y), mix(a.z, b.z), mix(a.d65, b.d65)};
}

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}
}  // namespace

glm::dvec3 xyz_to_linear_srgb(const glm::dvec3& c) {
    return {3.240479 * c.x - 1.537150 * c.y - 0.498535 * c.z,
            -0.969256 * c.x + 1.875991 * c.y + 0.041556 * c.z,
            0.055648 * c.x - 0.204043 * c.y + 1.057311 * c.z};
}

glm::dvec3 linear_srgb_to_xyz(const glm::dvec3& c) {
    return {0.412453 * c.x + 0.357580 * c.y + 0.180423 * c.z,
            0.212671 * c.x + 0.715160 * c.y + 0.072169 * c.z,
            0.019334 * c.x + 0.119193 * c.y + 0.950227 * c.z};
}

SpectrumRgb spectrum_to_rgb(const std::vector<double>& nm, const std::vector<double>& value,
                            bool d65, bool bounded) {
    if (nm.size() != value.size() || nm.size() < 2)
        throw Error("a spectrum needs at least two wavelength:value pairs");
    for (size_t i = 0; i < nm.size(); ++i) {
        if (!std::isfinite(nm[i]) || nm[i] <= 0.0)
            throw Error("wavelength " + num(nm[i]) + " is not a positive number of nm");
        if (i > 0 && !(nm[i] > nm[i - 1]))
            throw Error("wavelengths must ascend (" + num(nm[i - 1]) + " then " + num(nm[i]) + ")");
        if (!std::isfinite(value[i]) || value[i] < 0.0)
            throw Error("spectrum value " + num(value[i]) + " at " + num(nm[i]) +
                        " nm is not a finite number >= 0");
        if (bounded && value[i] > 1.0)
            throw Error("reflectance " + num(value[i]) + " at " + num(nm[i]) +
                        " nm is above 1 (creates energy)");
    }
    if (nm.back() < kCieFirstNm || nm.front() > kCieLastNm)
        throw Error("the spectrum (" + num(nm.front()) + " to " + num(nm.back()) +
                    " nm) misses the 360 to 830 nm that are integrated");
    // Mitsuba's quadrature, reproduced so that values agree: 1000 points from 360 to 830 nm
    // inclusive, each weighted 470 / 1000 nm; points outside the given range count as 0.
    const int steps = 1000;
    glm::dvec3 xyz(0.0);
    size_t k = 0;
    for (int i = 0; i < steps; ++i) {
        double lambda = kCieFirstNm + (i / double(steps - 1)) * (kCieLastNm - kCieFirstNm);
        if (lambda < nm.front() || lambda > nm.back()) continue;
        while (k + 2 < nm.size() && nm[k + 1] <= lambda) ++k;
        double w = (lambda - nm[k]) / (nm[k + 1] - nm[k]);
        double v = ((1.0 - w) * value[k] + w * value[k + 1]) * kYNormalization;
        CieRow c = cie_at(lambda);
        if (d65) v *= c.d65 * kD65Normalization;
        xyz += glm::dvec3(c.x, c.y, c.z) * v;
    }
    xyz *= (kCieLastNm - kCieFirstNm) / steps;
    glm::dvec3 rgb = xyz_to_linear_srgb(xyz);
    glm::dvec3 lo(0.0), hi = bounded ? glm::dvec3(1.0) : glm::dvec3(INFINITY);
    glm::dvec3 clamped = glm::clamp(rgb, lo, hi);
    return {glm::vec3(clamped), clamped != rgb};
}
}  // namespace tide
