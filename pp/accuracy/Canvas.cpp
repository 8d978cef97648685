#include "accuracy/Canvas.h"

#include "accuracy/BitmapFont.h"

#include <algorithm>
#include <cmath>

namespace ppfx::accuracy {

namespace {

bool insideMarker(Marker shape, double dx, double dy, double r) {
    switch (shape) {
    case Marker::Circle:
        return dx * dx + dy * dy <= r * r;
    case Marker::Square: {
        const double h = r * 0.85;
        return std::fabs(dx) <= h && std::fabs(dy) <= h;
    }
    case Marker::Diamond:
        return std::fabs(dx) + std::fabs(dy) <= r * 1.15;
    case Marker::Triangle: {
        // Pointing up: apex at (0, -r), base at y = r / 2 (image y grows downwards).
        const double top = -r * 1.1;
        const double base = r * 0.65;
        if (dy < top || dy > base) {
            return false;
        }
        const double halfWidth = (dy - top) / (base - top) * r * 1.1;
        return std::fabs(dx) <= halfWidth;
    }
    }
    return false;
}

} // namespace

Canvas::Canvas(int width, int height, Colour background)
    : width_(width), height_(height),
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), background) {}

Colour Canvas::pixel(int x, int y) const {
    return pixels_[static_cast<std::size_t>(y) * width_ + x];
}

void Canvas::blend(int x, int y, Colour colour, double coverage) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_ || !(coverage > 0.0)) {
        return;
    }
    const double a = std::min(coverage, 1.0);
    Colour& p = pixels_[static_cast<std::size_t>(y) * width_ + x];
    for (int k = 0; k < 3; ++k) {
        p[k] = static_cast<std::uint8_t>(std::lround(p[k] + (colour[k] - p[k]) * a));
    }
}

void Canvas::fillRect(int x0, int y0, int x1, int y1, Colour colour) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y) {
        for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) {
            blend(x, y, colour);
        }
    }
}

void Canvas::line(double x0, double y0, double x1, double y1, Colour colour, double thickness, int dash) {
    const double dx = x1 - x0;
    const double dy = y1 - y0;
    const double length = std::hypot(dx, dy);
    const int steps = std::max(1, static_cast<int>(std::ceil(length * 2.0)));
    const double half = thickness / 2.0;
    // Stamps small squares along the line: simple, and exact for the axis-parallel lines a plot mostly has.
    int lastX = -1;
    int lastY = -1;
    for (int i = 0; i <= steps; ++i) {
        const double t = static_cast<double>(i) / steps;
        const double along = t * length;
        if (dash > 0 && static_cast<int>(along / dash) % 2 == 1) {
            continue;
        }
        const double px = x0 + dx * t;
        const double py = y0 + dy * t;
        const int cx = static_cast<int>(std::floor(px));
        const int cy = static_cast<int>(std::floor(py));
        if (cx == lastX && cy == lastY) {
            continue;
        }
        lastX = cx;
        lastY = cy;
        for (int y = static_cast<int>(std::floor(py - half + 0.5));
             y < static_cast<int>(std::floor(py + half + 0.5)); ++y) {
            for (int x = static_cast<int>(std::floor(px - half + 0.5));
                 x < static_cast<int>(std::floor(px + half + 0.5)); ++x) {
                blend(x, y, colour);
            }
        }
    }
}

void Canvas::marker(double cx, double cy, double r, Marker shape, Colour colour) {
    const int x0 = static_cast<int>(std::floor(cx - r * 1.3)) - 1;
    const int x1 = static_cast<int>(std::ceil(cx + r * 1.3)) + 1;
    const int y0 = static_cast<int>(std::floor(cy - r * 1.3)) - 1;
    const int y1 = static_cast<int>(std::ceil(cy + r * 1.3)) + 1;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            int hits = 0;
            for (int sy = 0; sy < 4; ++sy) {
                for (int sx = 0; sx < 4; ++sx) {
                    const double px = x + (sx + 0.5) / 4.0;
                    const double py = y + (sy + 0.5) / 4.0;
                    hits += insideMarker(shape, px - cx, py - cy, r) ? 1 : 0;
                }
            }
            blend(x, y, colour, hits / 16.0);
        }
    }
}

void Canvas::text(int x, int y, const std::string& s, Colour colour, int scale) {
    int pen = x;
    for (char c : s) {
        const auto& g = glyph(c);
        for (int col = 0; col < kGlyphWidth; ++col) {
            for (int row = 0; row < kGlyphHeight; ++row) {
                if ((g[static_cast<std::size_t>(col)] >> row) & 1U) {
                    fillRect(pen + col * scale, y + row * scale, pen + col * scale + scale - 1,
                             y + row * scale + scale - 1, colour);
                }
            }
        }
        pen += kGlyphAdvance * scale;
    }
}

void Canvas::textVertical(int x, int y, const std::string& s, Colour colour, int scale) {
    // Rotated 90 degrees counter-clockwise: the string runs upwards from the bottom of its box.
    const int length = textWidth(s, scale);
    int pen = 0;
    for (char c : s) {
        const auto& g = glyph(c);
        for (int col = 0; col < kGlyphWidth; ++col) {
            for (int row = 0; row < kGlyphHeight; ++row) {
                if ((g[static_cast<std::size_t>(col)] >> row) & 1U) {
                    const int px = x + row * scale;
                    const int py = y + length - 1 - (pen + col * scale);
                    fillRect(px, py - scale + 1, px + scale - 1, py, colour);
                }
            }
        }
        pen += kGlyphAdvance * scale;
    }
}

int Canvas::textWidth(const std::string& s, int scale) {
    return s.empty() ? 0 : (static_cast<int>(s.size()) * kGlyphAdvance - 1) * scale;
}

int Canvas::textHeight(int scale) {
    return kGlyphHeight * scale;
}

image::Image Canvas::toImage() const {
    image::Image img =
        image::Image::allocate(width_, height_, 3, image::PixelType::U8, image::Encoding::Srgb);
    auto* out = reinterpret_cast<std::uint8_t*>(img.pixels.data());
    for (std::size_t i = 0; i < pixels_.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            out[i * 3 + static_cast<std::size_t>(k)] = pixels_[i][k];
        }
    }
    return img;
}

} // namespace ppfx::accuracy
