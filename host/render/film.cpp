#include "render/film.h"

#include <cmath>
#include <stdexcept>

#include "kernels/shared/aov.h"

namespace tide {
uint64_t Film::samples() const {
    uint64_t n = 0;
    for (const FilmPixel& p : pixels) n += static_cast<uint64_t>(p.count);
    return n;
}

glm::dvec3 Film::mean(size_t i) const {
    const FilmPixel& p = pixels[i];
    if (p.count == 0) return glm::dvec3(0.0);
    double k = 1.0 / (TIDE_FILM_SUM_SCALE * static_cast<double>(p.count));
    return glm::dvec3(p.sum_r, p.sum_g, p.sum_b) * k;
}

glm::dvec3 Film::second_moment(size_t i) const {
    const FilmPixel& p = pixels[i];
    if (p.count == 0) return glm::dvec3(0.0);
    return glm::dvec3(p.sq_r, p.sq_g, p.sq_b) / (TIDE_FILM_SQ_SCALE * static_cast<double>(p.count));
}

glm::dvec3 Film::variance(size_t i) const {
    const FilmPixel& p = pixels[i];
    if (p.count < 2) return glm::dvec3(0.0);
    double n = static_cast<double>(p.count);
    glm::dvec3 m = mean(i);
    return glm::max(glm::dvec3(0.0), (second_moment(i) - m * m) * (n / (n - 1.0)));
}

glm::dvec3 Film::std_error(size_t i) const {
    const FilmPixel& p = pixels[i];
    if (p.count < 2) return glm::dvec3(0.0);
    return glm::sqrt(variance(i) / static_cast<double>(p.count));
}

std::vector<float> Film::rgb() const {
    std::vector<float> out(3 * pixels.size());
    for (size_t i = 0; i < pixels.size(); ++i) {
        glm::dvec3 m = mean(i);
        out[3 * i + 0] = static_cast<float>(m.r);
        out[3 * i + 1] = static_cast<float>(m.g);
        out[3 * i + 2] = static_cast<float>(m.b);
    }
    return out;
}

double Film::aov_mean(size_t i, uint32_t c) const {
    const FilmPixel& p = pixels[i];
    if (p.count == 0) return 0.0;
    double scale = c < TIDE_AOV_REAL_CHANNELS ? TIDE_FILM_SUM_SCALE : 1.0;
    return static_cast<double>(aov[i * TIDE_AOV_CHANNELS + c]) /
           (scale * static_cast<double>(p.count));
}

Film::Summary Film::summary() const {
    Summary s;
    if (pixels.empty()) return s;
    double sum = 0.0, var_of_mean = 0.0, se2 = 0.0;
    for (size_t i = 0; i < pixels.size(); ++i) {
        glm::dvec3 m = mean(i), se = std_error(i);
        double l = (m.r + m.g + m.b) / 3.0;
        // The channels are correlated: bound the standard error of their average by the
        // average of their standard errors (Cauchy-Schwarz), so the image error is conservative.
        double se_l = (se.r + se.g + se.b) / 3.0;
        sum += l;
        var_of_mean += se_l * se_l;
        se2 += (se.r * se.r + se.g * se.g + se.b * se.b) / 3.0;
    }
    double n = static_cast<double>(pixels.size());
    s.mean = sum / n;
    s.mean_std_error = std::sqrt(var_of_mean) / n;
    s.rms_std_error = std::sqrt(se2 / n);
    return s;
}

void Film::merge(const Film& o) {
    if (o.width != width || o.height != height) throw std::invalid_argument("film sizes differ");
    if (o.aov.size() != aov.size()) throw std::invalid_argument("one film has AOV sums");
    for (size_t k = 0; k < aov.size(); ++k) aov[k] = sat_add_long(aov[k], o.aov[k]);
    for (size_t i = 0; i < pixels.size(); ++i) {
        FilmPixel& a = pixels[i];
        const FilmPixel& b = o.pixels[i];
        a.sum_r = sat_add_long(a.sum_r, b.sum_r);
        a.sum_g = sat_add_long(a.sum_g, b.sum_g);
        a.sum_b = sat_add_long(a.sum_b, b.sum_b);
        a.sq_r = sat_add_long(a.sq_r, b.sq_r);
        a.sq_g = sat_add_long(a.sq_g, b.sq_g);
        a.sq_b = sat_add_long(a.sq_b, b.sq_b);
        a.clamped = sat_add_long(a.clamped, b.clamped);
        a.count += b.count;
    }
}

Film::ClampReport Film::clamp_report() const {
    ClampReport r;
    for (const FilmPixel& p : pixels) {
        r.removed += static_cast<double>(p.clamped) / TIDE_FILM_SUM_SCALE;
        r.kept += static_cast<double>(p.sum_r + p.sum_g + p.sum_b) / (3.0 * TIDE_FILM_SUM_SCALE);
    }
    return r;
}
}  // namespace tide
