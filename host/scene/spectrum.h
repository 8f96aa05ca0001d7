// Spectra given as wavelength:value pairs, converted to linear sRGB as Mitsuba 3's RGB variants
// convert them (the values for its XML <spectrum value="400:0.1, 500:0.5, ...">).
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace tide {
struct SpectrumRgb {
    glm::vec3 rgb{0.0f};
    bool clamped = false;  // out of the sRGB gamut and clamped (Mitsuba warns, then clamps)
};

// Piecewise-linear spectrum through (nm[i], value[i]), zero outside [nm.front(), nm.back()] as
// in Mitsuba, integrated against the CIE 1931 2-degree matching functions over 360..830 nm,
// then XYZ to linear sRGB (Rec. 709 primaries, D65 white), as Mitsuba's RGB variants do:
//   d65: weighted by the D65 illuminant, so a flat spectrum 1 gives (1, 1, 1) (reflectances and
//     other quantities that are not emitted: a conductor's eta and k); else unweighted, for
//     emission (an equal-energy light is slightly pink in sRGB, as in Mitsuba).
//   bounded: values above 1 are errors and the result is clamped to [0, 1] (reflectances); else
//     only negative channels are clamped to 0.
// The values are Mitsuba's, normalization included: a flat reflectance 1 gives 0.999 in each
// channel (its Riemann sum and luminance constant are slightly off).
// Throws tide::Error (a message without file or line) for fewer than two pairs, wavelengths
// that are not finite, positive and strictly ascending or that miss 360..830 nm, and values
// that are not finite and >= 0 (and <= 1 when bounded).
SpectrumRgb spectrum_to_rgb(const std::vector<double>& nm, const std::vector<double>& value,
                            bool d65, bool bounded);

// Mitsuba's XYZ to linear sRGB matrix, and its inverse (Mitsuba's sRGB to XYZ).
glm::dvec3 xyz_to_linear_srgb(const glm::dvec3& xyz);
glm::dvec3 linear_srgb_to_xyz(const glm::dvec3& rgb);
}  // namespace tide
