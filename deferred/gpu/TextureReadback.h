// GPU -> CPU for the renderer's outputs: a texture's RGBA as float, rows flipped to the files' top-down
// order.
#pragma once

#include "gpu/Gl.h"
#include "image/Image.h"

namespace ppfx::deferred {

// An F32 RGBA image, encoding Linear (the caller relabels what it knows better).
image::Image readTextureRgba(GLuint texture, int width, int height);

// Picks `channels` components starting at `first` (1 gives gray, 3 RGB) into a new image of the same type.
image::Image selectChannels(const image::Image& rgba, int first, int channels);

// Converts an F32 image to `type` for writing; with toSrgb the colour channels (not alpha) go through the
// sRGB curve first. A U8 result is dithered by ditherAmplitude 8-bit steps peak to peak (the output rule's
// plan::kDitherAmplitude; 0 rounds plainly).
image::Image convertForFile(const image::Image& f32, image::PixelType type, bool toSrgb,
                            double ditherAmplitude = 0.0);

// A texture's RGB as a file of `type` stores it (`ppfx render -o` and the viewer's scene screenshots): values
// stored with `encoding`; linear values go through the sRGB curve when the file type's convention is sRGB.
image::Image readRgbForFile(GLuint texture, int width, int height, image::Encoding encoding,
                            image::PixelType type, double ditherAmplitude = 0.0);

} // namespace ppfx::deferred
