#include "gpu/ImageTransfer.h"

#include <cstring>
#include <memory>

namespace ppfx::gpu {

namespace {

GLenum glFormat(int channels) {
    switch (channels) {
    case 1:
        return GL_RED;
    case 2:
        return GL_RG;
    case 3:
        return GL_RGB;
    default:
        return GL_RGBA;
    }
}

} // namespace

GLenum glTypeFor(image::PixelType t) {
    switch (t) {
    case image::PixelType::U8:
        return GL_UNSIGNED_BYTE;
    case image::PixelType::U16:
        return GL_UNSIGNED_SHORT;
    case image::PixelType::F16:
        return GL_HALF_FLOAT;
    case image::PixelType::F32:
        return GL_FLOAT;
    }
    return GL_UNSIGNED_BYTE;
}

GLenum internalFormatFor(image::PixelType t) {
    switch (t) {
    case image::PixelType::U8:
        return GL_RGBA8;
    case image::PixelType::U16:
        return GL_RGBA16;
    case image::PixelType::F16:
        return GL_RGBA16F;
    case image::PixelType::F32:
        return GL_RGBA32F;
    }
    return GL_RGBA8;
}

TextureHandle uploadImage(const image::Image& img, GLenum target) {
    TextureHandle tex = createTexture(target);
    glTextureStorage2D(tex.get(), 1, internalFormatFor(img.type), img.width, img.height);
    const std::size_t row = img.rowBytes();
    // Not a std::vector: its zero-filling of every byte (33 MB for a 4K RGBA image) is overwritten at once.
    const std::unique_ptr<std::byte[]> flipped(new std::byte[img.byteSize()]);
    for (int y = 0; y < img.height; ++y) {
        std::memcpy(flipped.get() + static_cast<std::size_t>(img.height - 1 - y) * row,
                    img.pixels.data() + static_cast<std::size_t>(y) * row, row);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(tex.get(), 0, 0, 0, img.width, img.height, glFormat(img.channels),
                        glTypeFor(img.type), flipped.get());
    if (img.channels == 1) {
        const GLint swz[4] = {GL_RED, GL_RED, GL_RED, GL_ONE};
        glTextureParameteriv(tex.get(), GL_TEXTURE_SWIZZLE_RGBA, swz);
    } else if (img.channels == 2) {
        const GLint swz[4] = {GL_RED, GL_RED, GL_RED, GL_GREEN};
        glTextureParameteriv(tex.get(), GL_TEXTURE_SWIZZLE_RGBA, swz);
    }
    glTextureParameteri(tex.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(tex.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(tex.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(tex.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return tex;
}

image::Image readFramebuffer(int width, int height, int channels, image::PixelType type,
                             image::Encoding encoding) {
    image::Image img = image::Image::allocate(width, height, channels, type, encoding);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, glFormat(channels), glTypeFor(type), img.pixels.data());
    // Bottom-up to top-down in place, one row at a time: no second image-sized buffer.
    const std::size_t row = img.rowBytes();
    std::vector<std::byte> tmp(row);
    for (int y = 0; y < height / 2; ++y) {
        std::byte* a = img.pixels.data() + static_cast<std::size_t>(y) * row;
        std::byte* b = img.pixels.data() + static_cast<std::size_t>(height - 1 - y) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    return img;
}

} // namespace ppfx::gpu
