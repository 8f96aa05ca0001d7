// Shared helpers of the test suite.
#pragma once
#include <cstdlib>
#include <cstring>
#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cl/device.h"
#include "render/film.h"
#include "scene/scene.h"

namespace tide::test {
// The device the tests run on: TIDE_TEST_DEVICE (a --device spec), else the default choice.
inline DeviceInfo device() {
    const char* spec = std::getenv("TIDE_TEST_DEVICE");
    return select_device(spec ? spec : "");
}
// TIDE_TEST_SMALL=1 shrinks problem sizes (for the Oclgrind run, which interprets kernels).
inline bool small() {
    const char* s = std::getenv("TIDE_TEST_SMALL");
    return s && std::string(s) == "1";
}
// The two films hold the same bits (same size, every accumulator equal, the AOV sums too).
inline bool bitwise_equal(const Film& a, const Film& b) {
    return a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(FilmPixel)) ==
               0 &&
           a.aov == b.aov;
}
// Two-sided normal quantile z with P(|Z| > z) = p (bisection on erfc; tests only).
double normal_two_sided_quantile(double p);
// Per-test z for `tests` independent tests at family-wise significance alpha (Sidak).
double sidak_z(double alpha, double tests);
// Upper-tail p-value of a chi-square statistic with `dof` degrees of freedom (Wilson-Hilferty).
double chi_square_p(double chi2, int dof);

// The film's standard error, widened by what its fixed-point squares cannot resolve: each
// square is rounded to 2^-20 (TIDE_FILM_SQ_SCALE), so the variance is known to within half of
// that. Without it, pixels of large mean and tiny variance report an s.e. of 0.
glm::dvec3 std_error(const Film& f, size_t i);

// Rays through five points of pixel (x, y) of a w x h render of s: its centre and corners
// (the camera model of kernels/shared/generate_path.h).
struct Ray {
    glm::vec3 o, d;
};
std::vector<Ray> pixel_probes(const Scene& s, int w, int h, int x, int y);
// The exact radiance along a probe ray, or nullopt where the test does not know it.
using Exact = std::function<std::optional<glm::dvec3>(const Ray&)>;
// Every pixel of `film` whose five probes all have an exact value is within z s.e. (Sidak at
// family-wise 0.01 over pixels and channels, never looser than 3) plus `rel` of the probes'
// mean plus their spread over the pixel of that mean; at least min_pixels are tested.
void expect_exact_pixels(const Scene& s, const Film& film, const Exact& exact, double rel,
                         size_t min_pixels);
}  // namespace tide::test
