// Mitsuba's roughplastic tabulates its coat once per material: for cosines mu = 0 .. 1
// (TIDE_COAT_RES of them, the first at 1e-6), the transmittance T(mu) of light arriving from
// outside, and 2 x the mean of R(mu) mu for light arriving from inside (relative index 1/eta),
// R the rough interface's reflectance. Each is an integral over the visible normals m of the
// direction wi, by Gauss-Legendre quadrature on the unit square of the visible-normal sample
// (32 x 32 nodes for eta > 1, 128 x 128 below, as Mitsuba):
//   T(wi) = E[(1 - F(wi.m)) G1(wt, m)],  R(wi) = E[F(wi.m) G1(wr, m)],
// wt and wr the refracted and reflected directions (docs/brdfs.md, "Rough plastic").
#include "scene/rough_coat.h"

#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "kernels/shared/brdf_microfacet.h"

namespace tide {
namespace {
struct Quadrature {
    std::vector<double> x, w;  // nodes on [0, 1] and their weights (summing to 1)
};

// Gauss-Legendre nodes: the roots of P_n by Newton's method from Chebyshev guesses.
Quadrature gauss_legendre(int n) {
    Quadrature q;
    for (int i = 0; i < n; ++i) {
        double x = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 1.0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1.0, p1 = x;
            for (int k = 2; k <= n; ++k) {
                double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1.0);
            double dx = p1 / dp;
            x -= dx;
            if (std::fabs(dx) < 1e-15) break;
        }
        q.x.push_back(0.5 * (x + 1.0));
        q.w.push_back(1.0 / ((1.0 - x * x) * dp * dp));  // 2 / ((1 - x^2) P'^2), halved
    }
    return q;
}

// E[F G1] over the visible normals of wi: reflected (eta as given) or transmitted.
double coat_integral(const Microfacet& d, Vec3 wi, float eta, bool transmit) {
    Quadrature q = gauss_legendre(eta > 1.0f ? 32 : 128);
    double sum = 0.0;
    for (size_t a = 0; a < q.x.size(); ++a) {
        for (size_t b = 0; b < q.x.size(); ++b) {
            Vec3 m = mf_sample_h(d, wi, static_cast<float>(q.x[a]), static_cast<float>(q.x[b]));
            float c = v_dot(wi, m);
            if (!(c > 0.0f)) continue;
            float f = fresnel_dielectric(c, eta);
            Vec3 wo;
            if (transmit) {
                float sin2_t = (1.0f - c * c) / (eta * eta);
                if (sin2_t >= 1.0f) continue;
                float cos_t = std::sqrt(1.0f - sin2_t);
                wo = v_add(v_scale(wi, -1.0f / eta), v_scale(m, c / eta - cos_t));
                if (wo.z * wi.z >= 0.0f) continue;
                f = 1.0f - f;
            } else {
                wo = reflect_about(wi, m);
                if (wo.z <= 0.0f) continue;
            }
            if (v_dot(wo, m) * wo.z <= 0.0f) continue;  // the back of the microfacet
            sum += q.w[a] * q.w[b] * f * mf_g1(d, wo);
        }
    }
    return sum;
}

std::vector<float> make_table(float alpha, float eta, bool beckmann) {
    Microfacet d;
    d.ax = d.ay = std::fmax(alpha, 1e-4f);
    d.beckmann = beckmann;
    std::vector<float> t(TIDE_COAT_TABLE_SIZE);
    double internal = 0.0;
    for (uint32_t i = 0; i < TIDE_COAT_RES; ++i) {
        float mu = std::fmax(1e-6f, static_cast<float>(i) / (TIDE_COAT_RES - 1));
        Vec3 wi = vec3(std::sqrt(1.0f - mu * mu), 0.0f, mu);
        t[i] = static_cast<float>(coat_integral(d, wi, eta, true));
        internal += coat_integral(d, wi, 1.0f / eta, false) * mu;
    }
    t[TIDE_COAT_RES] = static_cast<float>(2.0 * internal / TIDE_COAT_RES);
    return t;
}
}  // namespace

const std::vector<float>& rough_coat_table(float alpha, float eta, bool beckmann) {
    static std::mutex mutex;
    static std::map<std::tuple<float, float, bool>, std::vector<float>> cache;
    std::lock_guard<std::mutex> lock(mutex);
    auto key = std::make_tuple(alpha, eta, beckmann);
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, make_table(alpha, eta, beckmann)).first;
    return it->second;
}
}  // namespace tide
