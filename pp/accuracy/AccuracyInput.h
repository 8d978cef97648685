// The inputs of the work-precision report: image files fitted to one working size (scaled to cover it, then
// centre-cropped), so every run of an effect costs the same, and synthetic pictures made in code.
#pragma once

#include "base/Diagnostic.h"
#include "image/Image.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::accuracy {

struct AccuracyInput {
    std::string name; // a short label for tables: the file's stem, or the synthetic picture's name
    std::string
        origin; // where it came from, without this machine's folders ("tests/data/sample.png", "ramp")
    image::Image image; // at the working size, in the file's own pixel type and encoding
};

// The synthetic pictures: "ramp" (float32 linear, smooth: red 0..2 across, green 0..1 up, blue a slow wave,
// alpha 1) and "noise" (8-bit sRGB RGBA, every channel hashed per pixel, alpha too).
const std::vector<std::string>& syntheticInputNames();
std::optional<AccuracyInput> makeSyntheticInput(const std::string& name, int width, int height);

// Reads an image file (PPI001-PPI006 on failure) and fits it to width x height.
std::optional<AccuracyInput> loadInput(const std::string& path, const std::string& origin, int width,
                                       int height, Diagnostics& diags);

// Scales img to cover width x height (area average when shrinking, bilinear when enlarging, per channel in
// the stored encoding) and crops the centre; the pixel type, channels and encoding stay.
image::Image fitToSize(const image::Image& img, int width, int height);

} // namespace ppfx::accuracy
