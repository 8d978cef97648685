#include "scene/RgbaImage.h"

#include <cstring>

namespace ppfx::deferred {

namespace {

// The bytes of 1.0 in each pixel type, for the alpha channel that RGB images lack.
void writeOne(std::byte* dst, image::PixelType type) {
    switch (type) {
    case image::PixelType::U8: {
        const std::uint8_t v = 0xFF;
        std::memcpy(dst, &v, 1);
        break;
    }
    case image::PixelType::U16: {
        const std::uint16_t v = 0xFFFF;
        std::memcpy(dst, &v, 2);
        break;
    }
    case image::PixelType::F16: {
        const std::uint16_t v = 0x3C00;
        std::memcpy(dst, &v, 2);
        break;
    }
    case image::PixelType::F32: {
        const float v = 1.0f;
        std::memcpy(dst, &v, 4);
        break;
    }
    }
}

} // namespace

image::Image toRgba(const image::Image& in) {
    if (in.channels == 4) {
        return in;
    }
    image::Image out = image::Image::allocate(in.width, in.height, 4, in.type, in.encoding);
    const std::size_t bpc = image::bytesPerChannel(in.type);
    const std::size_t pixels = static_cast<std::size_t>(in.width) * in.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::byte* src = in.pixels.data() + i * in.channels * bpc;
        std::byte* dst = out.pixels.data() + i * 4 * bpc;
        const bool grey = in.channels <= 2;
        for (int c = 0; c < 3; ++c) {
            std::memcpy(dst + c * bpc, src + (grey ? 0 : c) * bpc, bpc);
        }
        const bool hasAlpha = in.channels == 2;
        if (hasAlpha) {
            std::memcpy(dst + 3 * bpc, src + bpc, bpc);
        } else {
            writeOne(dst + 3 * bpc, in.type);
        }
    }
    return out;
}

} // namespace ppfx::deferred
