#include "image/Colour.h"

#include <cmath>

namespace ppfx::image {

// The curves are defined on [0,1]; negative values (out-of-gamut colours from wide-gamut sources, filter
// undershoot) are mirrored so that the functions stay monotonic and invertible over the whole real line.

double srgbToLinear(double encoded) {
    if (std::isnan(encoded)) {
        return encoded;
    }
    const double a = std::fabs(encoded);
    const double result = a <= 0.04045 ? a / 12.92 : std::pow((a + 0.055) / 1.055, 2.4);
    return std::copysign(result, encoded);
}

double linearToSrgb(double linear) {
    if (std::isnan(linear)) {
        return linear;
    }
    const double a = std::fabs(linear);
    const double result = a <= 0.0031308 ? a * 12.92 : 1.055 * std::pow(a, 1.0 / 2.4) - 0.055;
    return std::copysign(result, linear);
}

// Evaluated in double and rounded once, so the float results are the correctly rounded curve values rather
// than carrying the error of a float pow (the threshold comparisons then also agree with the double
// versions).
float srgbToLinear(float encoded) {
    return static_cast<float>(srgbToLinear(static_cast<double>(encoded)));
}

float linearToSrgb(float linear) {
    return static_cast<float>(linearToSrgb(static_cast<double>(linear)));
}

} // namespace ppfx::image
