// Image <-> texture transfers in the image's native type (no float conversion on the CPU: uploading floats
// into a half texture costs 400 ms at 4K on llvmpipe). Files are top-down, GL textures bottom-up: rows are
// flipped, so texel (0,0) is the lower-left pixel of the picture, as in the original engine.
#pragma once

#include "base/Diagnostic.h"
#include "gpu/GlObject.h"
#include "image/Image.h"

#include <optional>

namespace ppfx::gpu {

// A 2D texture holding img (1-4 channels; gray is swizzled to RGB, gray+alpha to RGB+A, RGB gets alpha 1).
// Internal format by type: RGBA8, RGBA16, RGBA16F, RGBA32F.
TextureHandle uploadImage(const image::Image& img, GLenum target = GL_TEXTURE_2D);

GLenum internalFormatFor(image::PixelType t);
// The GL component type of a pixel type (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_HALF_FLOAT, GL_FLOAT).
GLenum glTypeFor(image::PixelType t);

// Reads the colour attachment of the bound read framebuffer into an image of the given type and channel count
// (3 or 4), top-down.
image::Image readFramebuffer(int width, int height, int channels, image::PixelType type,
                             image::Encoding encoding);

} // namespace ppfx::gpu
