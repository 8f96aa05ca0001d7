#include "render/image_error.h"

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
    ImageError e;
    const size_t n = image.size();
    for (size_t i = 0; i < n; ++i) {
        glm::dvec3 v = image.mean(i), r = reference.mean(i);
        for (int c = 0; c < 3; ++c) {
            double d2 = (v[c] - r[c]) * (v[c] - r[c]);
            e.mse += d2;
            e.rel_mse += d2 / (r[c] * r[c] + kRelEpsilon);
        }
    }
    if (n > 0) {
        e.mse /= 3.0 * n;
        e.rel_mse /= 3.0 * n;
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
