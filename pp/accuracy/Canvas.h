// A small RGB raster for the report's plot: lines (solid or dashed), rectangles, markers with anti-aliased
// edges, and text in the built-in bitmap font. Origin at the top-left, as in image files.
#pragma once

#include "image/Image.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ppfx::accuracy {

using Colour = std::array<std::uint8_t, 3>;

enum class Marker { Circle, Square, Triangle, Diamond };

class Canvas {
public:
    Canvas(int width, int height, Colour background);

    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    [[nodiscard]] Colour pixel(int x, int y) const;

    // Blends colour over the pixel with coverage in [0, 1]; outside the canvas nothing happens.
    void blend(int x, int y, Colour colour, double coverage = 1.0);
    void fillRect(int x0, int y0, int x1, int y1, Colour colour); // inclusive corners, any order
    // A line of the given thickness (pixels); dash > 0 draws dash pixels on, dash pixels off.
    void line(double x0, double y0, double x1, double y1, Colour colour, double thickness = 1.0,
              int dash = 0);
    // A filled marker of radius r centred at (cx, cy), edges anti-aliased (4x4 samples per pixel).
    void marker(double cx, double cy, double r, Marker shape, Colour colour);
    // Text with its top-left corner at (x, y), each font pixel scale x scale; vertical text reads bottom to
    // top, its top-left corner (of the rotated box) at (x, y).
    void text(int x, int y, const std::string& s, Colour colour, int scale = 1);
    void textVertical(int x, int y, const std::string& s, Colour colour, int scale = 1);
    [[nodiscard]] static int textWidth(const std::string& s, int scale = 1);
    [[nodiscard]] static int textHeight(int scale = 1);

    // An 8-bit sRGB RGB image of the canvas.
    [[nodiscard]] image::Image toImage() const;

private:
    int width_;
    int height_;
    std::vector<Colour> pixels_;
};

} // namespace ppfx::accuracy
