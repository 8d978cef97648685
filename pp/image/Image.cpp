#include "image/Image.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>

namespace ppfx::image {

std::size_t bytesPerChannel(PixelType t) {
    switch (t) {
    case PixelType::U8:
        return 1;
    case PixelType::U16:
    case PixelType::F16:
        return 2;
    case PixelType::F32:
        return 4;
    }
    return 1;
}

const char* pixelTypeName(PixelType t) {
    switch (t) {
    case PixelType::U8:
        return "uint8";
    case PixelType::U16:
        return "uint16";
    case PixelType::F16:
        return "half";
    case PixelType::F32:
        return "float";
    }
    return "unknown";
}

bool isFloat(PixelType t) {
    return t == PixelType::F16 || t == PixelType::F32;
}

namespace {

std::size_t channelOffset(const Image& img, int x, int y, int c) {
    assert(x >= 0 && x < img.width && y >= 0 && y < img.height && c >= 0 && c < img.channels);
    return ((static_cast<std::size_t>(y) * img.width + x) * img.channels + c) * bytesPerChannel(img.type);
}

// memcpy keeps the accesses free of alignment and aliasing assumptions about the byte vector.
template <typename T>
T load(const std::byte* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

template <typename T>
void put(std::byte* p, T v) {
    std::memcpy(p, &v, sizeof v);
}

template <typename T>
T toUnorm(float v, float scale) {
    // NaN has no meaningful integer; 0 is what a clamp towards black would give.
    if (std::isnan(v)) {
        return 0;
    }
    const float clamped = std::clamp(v, 0.0f, 1.0f);
    return static_cast<T>(std::lround(clamped * scale));
}

} // namespace

float Image::sample(int x, int y, int c) const {
    const std::byte* p = pixels.data() + channelOffset(*this, x, y, c);
    switch (type) {
    case PixelType::U8:
        return static_cast<float>(load<std::uint8_t>(p)) / 255.0f;
    case PixelType::U16:
        return static_cast<float>(load<std::uint16_t>(p)) / 65535.0f;
    case PixelType::F16:
        return halfToFloat(load<std::uint16_t>(p));
    case PixelType::F32:
        return load<float>(p);
    }
    return 0.0f;
}

void Image::store(int x, int y, int c, float v) {
    std::byte* p = pixels.data() + channelOffset(*this, x, y, c);
    switch (type) {
    case PixelType::U8:
        put(p, toUnorm<std::uint8_t>(v, 255.0f));
        break;
    case PixelType::U16:
        put(p, toUnorm<std::uint16_t>(v, 65535.0f));
        break;
    case PixelType::F16:
        put(p, floatToHalf(v));
        break;
    case PixelType::F32:
        put(p, v);
        break;
    }
}

Image Image::allocate(int width, int height, int channels, PixelType type, Encoding encoding) {
    Image img = allocateForOverwrite(width, height, channels, type, encoding);
    std::fill(img.pixels.begin(), img.pixels.end(), std::byte{0});
    return img;
}

Image Image::allocateForOverwrite(int width, int height, int channels, PixelType type, Encoding encoding) {
    Image img;
    // Negative sizes would wrap in the size_t arithmetic of byteSize(); an empty image is the safe reading.
    img.width = std::max(width, 0);
    img.height = std::max(height, 0);
    img.channels = std::max(channels, 0);
    img.type = type;
    img.encoding = encoding;
    img.pixels.resize(img.byteSize());
    return img;
}

float halfToFloat(std::uint16_t h) {
    const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
    const std::uint32_t exponent = (h >> 10) & 0x1Fu;
    const std::uint32_t mantissa = h & 0x3FFu;

    if (exponent == 0) {
        // Zero or denormal: mantissa * 2^-24, exact in float because both factors are.
        const float magnitude = static_cast<float>(mantissa) * 0x1p-24f;
        return sign != 0 ? -magnitude : magnitude;
    }
    if (exponent == 31) {
        // Inf or NaN; the NaN payload moves to the top of the float mantissa so it survives a round trip.
        return std::bit_cast<float>(sign | 0x7F800000u | (mantissa << 13));
    }
    return std::bit_cast<float>(sign | ((exponent + (127 - 15)) << 23) | (mantissa << 13));
}

std::uint16_t floatToHalf(float f) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
    const auto sign = static_cast<std::uint16_t>((bits >> 16) & 0x8000u);
    const std::uint32_t magnitude = bits & 0x7FFFFFFFu;

    if (magnitude >= 0x7F800000u) {
        if (magnitude == 0x7F800000u) {
            return sign | 0x7C00u;
        }
        // Keep NaN a NaN even when its payload lives only in the low bits that are cut off (the quiet bit).
        const auto payload = static_cast<std::uint16_t>((magnitude >> 13) & 0x3FFu);
        return sign | 0x7C00u | 0x200u | payload;
    }
    // 65520 is halfway between 65504 (odd mantissa) and 65536: ties to even round it, and all above, to Inf.
    if (magnitude >= 0x477FF000u) {
        return sign | 0x7C00u;
    }
    if (magnitude >= 0x38800000u) {
        // Normal half. Rebias the exponent; adding the rounding increment may carry into the exponent, which
        // is exactly the right result (up to 65504 -> no overflow here, handled above).
        const std::uint32_t rebased = magnitude - ((127u - 15u) << 23);
        std::uint32_t half = rebased >> 13;
        const std::uint32_t rest = rebased & 0x1FFFu;
        if (rest > 0x1000u || (rest == 0x1000u && (half & 1u) != 0)) {
            ++half;
        }
        return static_cast<std::uint16_t>(sign | half);
    }
    // 2^-25 is the tie between 0 and the smallest denormal; even wins, so it and everything below become
    // zero.
    if (magnitude <= 0x33000000u) {
        return sign;
    }
    // Denormal half: value / 2^-24, from the float's mantissa with its implicit bit. A carry out of the
    // mantissa lands on 0x400, the smallest normal, which is again right.
    const std::uint32_t exponent = magnitude >> 23; // 102..112 here
    const std::uint32_t full = (magnitude & 0x7FFFFFu) | 0x800000u;
    const std::uint32_t shift = 126u - exponent; // 14..24
    std::uint32_t half = full >> shift;
    const std::uint32_t rest = full & ((1u << shift) - 1u);
    const std::uint32_t halfway = 1u << (shift - 1u);
    if (rest > halfway || (rest == halfway && (half & 1u) != 0)) {
        ++half;
    }
    return static_cast<std::uint16_t>(sign | half);
}

} // namespace ppfx::image
