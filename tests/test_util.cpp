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
}  // namespace tide::test
