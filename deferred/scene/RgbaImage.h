// Scene textures are always four channels: one upload path in the renderer, and alpha (MASK, BLEND) is
// where glTF expects it whatever the file stored.
#pragma once

#include "image/Image.h"

namespace ppfx::deferred {

// Y -> YYY1, YA -> YYYA, RGB -> RGB1, RGBA unchanged; the pixel type and encoding are kept.
image::Image toRgba(const image::Image& in);

} // namespace ppfx::deferred
