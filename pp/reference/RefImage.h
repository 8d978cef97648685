// Float64 RGBA images and GL-exact texture sampling for the CPU references. Rows are bottom-up, as in GL
// textures, so a reference formula reads exactly like its shader: texel (0,0) is the lower-left pixel and
// normalized coordinate u addresses texel u * width - 0.5.
#pragma once

#include "image/Image.h"

#include <array>
#include <vector>

namespace ppfx::reference {

using Rgba = std::array<double, 4>;

struct RefImage {
    int width = 0;
    int height = 0;
    std::vector<Rgba> pixels; // bottom-up rows

    static RefImage make(int w, int h, Rgba fill = {0, 0, 0, 1});
    [[nodiscard]] const Rgba& at(int x, int y) const {
        return pixels[static_cast<std::size_t>(y) * width + x];
    }
    Rgba& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

enum class Address { Clamp, Repeat, Mirror };

// Bilinear filtering at normalized coordinates with the given addressing, as GL_LINEAR does (in double).
Rgba sampleLinear(const RefImage& img, double u, double v, Address a = Address::Clamp);
// Nearest filtering (GL_NEAREST).
Rgba sampleNearest(const RefImage& img, double u, double v, Address a = Address::Clamp);

// From a file image (top-down, 1-4 channels, any type) to RGBA double, with GL's channel expansion (gray to
// RGB, missing alpha 1). Values are taken as stored: colour-space conversion is the caller's.
RefImage fromImage(const image::Image& img);

// Per-channel helpers used by references to mimic the chain's storage.
double quantizeUnorm8(double v); // clamp to [0,1], round to 1/255
double quantizeHalf(double v);   // nearest half (Inf beyond 65504, as the GPU)

} // namespace ppfx::reference
