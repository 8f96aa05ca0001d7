// Shared helpers of the test suite.
#pragma once
#include <cstdlib>
#include <string>

#include "cl/device.h"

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
// Two-sided normal quantile z with P(|Z| > z) = p (bisection on erfc; tests only).
double normal_two_sided_quantile(double p);
// Per-test z for `tests` independent tests at family-wise significance alpha (Sidak).
double sidak_z(double alpha, double tests);
// Upper-tail p-value of a chi-square statistic with `dof` degrees of freedom (Wilson-Hilferty).
double chi_square_p(double chi2, int dof);
}  // namespace tide::test
