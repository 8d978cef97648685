// The dither of the output rule on the CPU: the same offsets as shaders/common/output.glsl, for images the
// CPU quantizes to 8 bits itself (the deferred renderer's files). See the shader for the reasoning.
#pragma once

#include <cstdint>

namespace ppfx::image {

// The hash the shader uses ("lowbias32").
std::uint32_t ditherHash(std::uint32_t x);

// Uniform in [-0.5, 0.5) for a pixel and a salt, bit for bit what ppfx_ditherOffset returns.
float ditherOffset(std::uint32_t x, std::uint32_t y, std::uint32_t salt);

} // namespace ppfx::image
