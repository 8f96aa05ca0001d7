// The film read back from the device: exact fixed-point sums per pixel (kernels/shared/
// scene_types.h, FilmPixel), and the estimates made from them: the mean radiance per pixel and
// its standard error, from the per-pixel sample variance.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "kernels/shared/scene_types.h"

namespace tide {
struct Film {
    int width = 0, height = 0;
    std::vector<FilmPixel> pixels;
    // With Mitsuba's aov integrator: TIDE_AOV_CHANNELS exact sums per pixel, pixel-major
    // (kernels/shared/aov.h); empty otherwise.
    std::vector<int64_t> aov;

    size_t size() const { return pixels.size(); }
    uint64_t samples() const;                  // total over all pixels
    glm::dvec3 mean(size_t i) const;           // mean radiance of pixel i
    glm::dvec3 second_moment(size_t i) const;  // mean squared radiance of pixel i
    glm::dvec3 variance(size_t i) const;       // sample variance of pixel i (n - 1 denominator)
    glm::dvec3 std_error(size_t i) const;      // standard error of mean(i)
    std::vector<float> rgb() const;            // mean radiance, 3 floats per pixel, row by row
    double aov_mean(size_t i, uint32_t channel) const;  // mean of an AOV channel at pixel i

    // Whole-image error estimate: the mean over pixels of the channel-averaged radiance, its
    // standard error (pixels are independent), and the root mean square over pixels and
    // channels of the per-pixel standard errors.
    struct Summary {
        double mean = 0.0, mean_std_error = 0.0, rms_std_error = 0.0;
    };
    Summary summary() const;

    // Energy (channel mean, summed over samples) the firefly clamp removed and the energy kept.
    struct ClampReport {
        double removed = 0.0, kept = 0.0;
        double fraction() const { return removed > 0.0 ? removed / (removed + kept) : 0.0; }
    };
    ClampReport clamp_report() const;

    // Adds another film of the same size (and the same AOV sums, or none): exact, so merging
    // partial renders gives the bits of one render of all their samples.
    void merge(const Film& other);
};
}  // namespace tide
