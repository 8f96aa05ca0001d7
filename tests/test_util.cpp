#include "test_util.h"

#include <cmath>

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
}  // namespace tide::test
