// CIE colorimetric tables, 360 to 830 nm in 5 nm steps, as data for spectrum.cpp.
#pragma once

namespace tide {
constexpr int kCieSamples = 95;  // 360, 365, ..., 830 nm
constexpr double kCieFirstNm = 360.0, kCieLastNm = 830.0;

struct CieRow {
    double nm;       // wavelength
    double x, y, z;  // CIE 1931 2-degree colour matching functions x-bar, y-bar, z-bar
    double d65;      // CIE standard illuminant D65, relative power (100 at 560 nm)
};
extern const CieRow kCieTable[kCieSamples];
}  // namespace tide
