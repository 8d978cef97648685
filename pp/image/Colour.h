// The sRGB transfer functions (IEC 61966-2-1, piecewise, not the 2.2 power), in float and double. The GPU
// side implements the same curves in shaders/common/colour.glsl; tests hold the two together.
#pragma once

namespace ppfx::image {

double srgbToLinear(double encoded);
double linearToSrgb(double linear);
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

} // namespace ppfx::image
