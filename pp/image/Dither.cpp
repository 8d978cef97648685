#include "image/Dither.h"

namespace ppfx::image {

std::uint32_t ditherHash(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

float ditherOffset(std::uint32_t x, std::uint32_t y, std::uint32_t salt) {
    const std::uint32_t h = ditherHash(x ^ ditherHash(y ^ ditherHash(salt)));
    return static_cast<float>(h >> 8u) * (1.0f / 16777216.0f) - 0.5f;
}

} // namespace ppfx::image
