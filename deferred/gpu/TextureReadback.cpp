#include "gpu/TextureReadback.h"

#include "image/Colour.h"
#include "image/Dither.h"
#include "image/ImageFile.h"

#include <cstring>
#include <vector>

namespace ppfx::deferred {

image::Image readTextureRgba(GLuint texture, int width, int height) {
    image::Image img =
        image::Image::allocate(width, height, 4, image::PixelType::F32, image::Encoding::Linear);
    std::vector<float> rows(static_cast<std::size_t>(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(rows.size() * sizeof(float)),
                      rows.data());
    const std::size_t row = static_cast<std::size_t>(width) * 4 * sizeof(float);
    for (int y = 0; y < height; ++y) {
        std::memcpy(img.pixels.data() + static_cast<std::size_t>(height - 1 - y) * row,
                    reinterpret_cast<const std::byte*>(rows.data()) + static_cast<std::size_t>(y) * row, row);
    }
    return img;
}

image::Image selectChannels(const image::Image& rgba, int first, int channels) {
    image::Image out = image::Image::allocate(rgba.width, rgba.height, channels, rgba.type, rgba.encoding);
    for (int y = 0; y < rgba.height; ++y) {
        for (int x = 0; x < rgba.width; ++x) {
            for (int c = 0; c < channels; ++c) {
                out.store(x, y, c, rgba.sample(x, y, first + c));
            }
        }
    }
    return out;
}

image::Image convertForFile(const image::Image& f32, image::PixelType type, bool toSrgb,
                            double ditherAmplitude) {
    const image::Encoding enc = toSrgb ? image::Encoding::Srgb : f32.encoding;
    image::Image out = image::Image::allocate(f32.width, f32.height, f32.channels, type, enc);
    const bool alpha = f32.channels == 2 || f32.channels == 4;
    const float dither = type == image::PixelType::U8 ? static_cast<float>(ditherAmplitude / 255.0) : 0.0f;
    for (int y = 0; y < f32.height; ++y) {
        // The shader's pixel coordinates count rows from the bottom; so do these, so that a GPU and a CPU
        // quantization of the same picture use the same pattern.
        const auto row = static_cast<std::uint32_t>(f32.height - 1 - y);
        for (int x = 0; x < f32.width; ++x) {
            const float offset =
                dither != 0.0f ? image::ditherOffset(static_cast<std::uint32_t>(x), row, 0u) * dither : 0.0f;
            for (int c = 0; c < f32.channels; ++c) {
                float v = f32.sample(x, y, c);
                const bool colour = !(alpha && c == f32.channels - 1);
                if (toSrgb && colour) {
                    v = image::linearToSrgb(v);
                }
                out.store(x, y, c, v + offset);
            }
        }
    }
    return out;
}

image::Image readRgbForFile(GLuint texture, int width, int height, image::Encoding encoding,
                            image::PixelType type, double ditherAmplitude) {
    image::Image rgba = readTextureRgba(texture, width, height);
    rgba.encoding = encoding;
    const bool toSrgb =
        image::fileEncoding(type) == image::Encoding::Srgb && encoding == image::Encoding::Linear;
    image::Image out = convertForFile(selectChannels(rgba, 0, 3), type, toSrgb, ditherAmplitude);
    out.encoding = toSrgb ? image::Encoding::Srgb : encoding;
    return out;
}

} // namespace ppfx::deferred
