#include "render/image_error.h"

#include <cmath>
#include <limits>
#include <string>

#include "error.h"

namespace tide {
namespace {
constexpr double kRelEpsilon = 0.01;
}

ImageError image_error(const Film& image, const Film& reference) {
    if (image.width != reference.width || image.height != reference.height)
        throw Error("image error: a " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " image against a " +
                    std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                    " reference");
    return image_error(image.rgb(), reference.rgb());
}

ImageError image_error(const std::vector<float>& image, const std::vector<float>& reference) {
    ImageError e;
    for (size_t i = 0; i < image.size(); ++i) {
        double r = reference[i];
        double d = std::isfinite(image[i]) ? image[i] - r : std::numeric_limits<double>::infinity();
        e.mse += d * d;
        e.rel_mse += d * d / (r * r + kRelEpsilon);
    }
    if (!image.empty()) {
        e.mse /= static_cast<double>(image.size());
        e.rel_mse /= static_cast<double>(image.size());
    }
    return e;
}

ImageError reference_error(const Film& reference) {
    ImageError e;
    const size_t n = reference.size();
    for (size_t i = 0; i < n; ++i) {
        glm::dvec3 se = reference.std_error(i), r = reference.mean(i);
        for (int c = 0; c < 3; ++c) {
            e.mse += se[c] * se[c];
            e.rel_mse += se[c] * se[c] / (r[c] * r[c] + kRelEpsilon);
        }
    }
    if (n > 0) {
        e.mse /= 3.0 * n;
        e.rel_mse /= 3.0 * n;
    }
    return e;
}
}  // namespace tide
