#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene/scene.h"

namespace tide::test {
double normal_two_sided_quantile(double p) {
    double lo = 0.0, hi = 40.0;
    for (int i = 0; i < 200; ++i) {
        double mid = 0.5 * (lo + hi);
        (std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
double sidak_z(double alpha, double tests) {
    return normal_two_sided_quantile(1.0 - std::pow(1.0 - alpha, 1.0 / tests));
}
double chi_square_p(double chi2, int dof) {
    if (dof < 1) return 1.0;
    double k = dof,
           z = (std::cbrt(chi2 / k) - (1.0 - 2.0 / (9.0 * k))) / std::sqrt(2.0 / (9.0 * k));
    return 0.5 * std::erfc(z / std::sqrt(2.0));
}

glm::dvec3 std_error(const Film& f, size_t i) {
    glm::dvec3 se = f.std_error(i);
    double q = 0.5 / TIDE_FILM_SQ_SCALE / double(std::max<int64_t>(f.pixels[i].count, 1));
    return glm::sqrt(se * se + glm::dvec3(q));
}

std::vector<Ray> pixel_probes(const Scene& s, int w, int h, int x, int y) {
    Camera c = make_camera(s.camera, w, h);
    glm::vec3 o(c.pos_x, c.pos_y, c.pos_z), fwd(c.fwd_x, c.fwd_y, c.fwd_z),
        right(c.right_x, c.right_y, c.right_z), up(c.up_x, c.up_y, c.up_z);
    std::vector<Ray> out;
    const float offs[5][2] = {
        {0.5f, 0.5f}, {0.01f, 0.01f}, {0.99f, 0.01f}, {0.01f, 0.99f}, {0.99f, 0.99f}};
    for (const auto& f : offs) {
        float sx = (x + f[0]) / w, ty = (y + f[1]) / h;
        out.push_back({o, glm::normalize(fwd + (2 * sx - 1) * right + (1 - 2 * ty) * up)});
    }
    return out;
}

void expect_exact_pixels(const Scene& s, const Film& film, const Exact& exact, double rel,
                         size_t min_pixels) {
    const int w = film.width, h = film.height;
    const double z = std::max(3.0, sidak_z(0.01, 3.0 * w * h));
    size_t tested = 0;
    int bad = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec3 sum(0.0), lo(1e30), hi(-1e30);
            bool known = true;
            for (const Ray& ray : pixel_probes(s, w, h, x, y)) {
                std::optional<glm::dvec3> e = exact(ray);
                if (!e) {
                    known = false;
                    break;
                }
                sum += *e;
                lo = glm::min(lo, *e);
                hi = glm::max(hi, *e);
            }
            if (!known) continue;
            ++tested;
            size_t i = static_cast<size_t>(y) * w + x;
            glm::dvec3 expected = sum / 5.0, m = film.mean(i), se = std_error(film, i);
            for (int c = 0; c < 3; ++c) {
                double tol = z * se[c] + rel * expected[c] + (hi[c] - lo[c]) + 1e-6;
                if (std::fabs(m[c] - expected[c]) > tol && ++bad <= 5)
                    ADD_FAILURE() << "pixel (" << x << ", " << y << ") channel " << c << ": "
                                  << m[c] << " +- " << se[c] << ", expected " << expected[c];
            }
        }
    EXPECT_EQ(bad, 0);
    EXPECT_GE(tested, min_pixels) << "too few pixels have a known exact value";
}
}  // namespace tide::test
