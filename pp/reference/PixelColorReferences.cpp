// References of the per-pixel colour materials: ColorBlackAndWhite, ColorBleach, ColorBrighten, ColorFilter,
// ColorClipper, ColorSquisher, ColorPosterize, ColorSepia2, ColorThermal, ColorCrazyBars, ColorCrazyColors,
// ColorTiles. Formulas: pixellight-behaviour §3.3, with the fixes and decisions of docs/effects/<Effect>.md
// (alpha kept; Thermal's bands closed below; Squisher's empty ranges are steps; Sepia2 a true 3x4 matrix;
// Posterize's powers odd-symmetric; Brighten capped at max(1, c); Tiles square in pixels).
#include "reference/Reference.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ppfx::reference {

namespace {

double lerp(double a, double b, double t) {
    return a + (b - a) * t;
}

double weight(const ReferenceInputs& in) {
    return param(in, "EffectWeight", 1.0);
}

// rgb = mix(c, f(c), EffectWeight) with alpha kept: the shape of every colour effect here.
template <typename F>
RefImage colourMap(const ReferenceInputs& in, F f) {
    const double w = weight(in);
    return forEachPixel(in.width, in.height, [&](int x, int y, double u, double v) {
        const Rgba c = sampleLinear(*in.source, u, v);
        const std::array<double, 3> r = f(c, x, y, u, v);
        return Rgba{lerp(c[0], r[0], w), lerp(c[1], r[1], w), lerp(c[2], r[2], w), c[3]};
    });
}

double dot3(const Rgba& c, const std::vector<double>& l) {
    return c[0] * l[0] + c[1] * l[1] + c[2] * l[2];
}

// The original's weights: (0.299, 0.587, 0.184), 0.184 being a typo of 0.114 kept as the look.
const std::vector<double> kTypoLuminance = {0.299, 0.587, 0.184};

RefImage blackAndWhite(const ReferenceInputs& in) {
    const std::vector<double> l = paramVec(in, "LuminanceConvert", kTypoLuminance);
    const double middle = param(in, "MiddleIntensity", 0.5);
    return colourMap(in, [&](const Rgba& c, int, int, double, double) {
        const double t = dot3(c, l) > middle ? 1.0 : 0.0;
        return std::array<double, 3>{t, t, t};
    });
}

RefImage bleach(const ReferenceInputs& in) {
    const double opacity = param(in, "Opacity", 1.0);
    return colourMap(in, [&](const Rgba& c, int, int, double, double) {
        const double lum = 0.25 * c[0] + 0.65 * c[1] + 0.1 * c[2];
        const double s = std::clamp(10.0 * (lum - 0.45), 0.0, 1.0);
        const double a = opacity * c[3]; // the pixel's alpha masks the effect
        std::array<double, 3> out{};
        for (int k = 0; k < 3; ++k) {
            const double multiply = 2.0 * c[k] * lum;
            const double screen = 1.0 - 2.0 * (1.0 - lum) * (1.0 - c[k]);
            out[k] = a * lerp(multiply, screen, s) + (1.0 - a) * c[k];
        }
        return out;
    });
}

RefImage brighten(const ReferenceInputs& in) {
    const std::vector<double> blend = paramVec(in, "BlendColor", {1.0, 1.0, 1.0});
    const double opacity = param(in, "Opacity", 0.5);
    return colourMap(in, [&](const Rgba& c, int, int, double, double) {
        std::array<double, 3> out{};
        for (int k = 0; k < 3; ++k) {
            const double b = c[k] * (1.0 - opacity) + blend[k] * opacity;
            out[k] = std::min(b, std::max(1.0, c[k])); // no brighter than white, unless the input already was
        }
        return out;
    });
}

RefImage colorFilter(const ReferenceInputs& in) {
    const std::vector<double> f = paramVec(in, "Filter", {1.0, 0.4, 0.4, 1.0});
    return colourMap(in, [&](const Rgba& c, int, int, double, double) {
        return std::array<double, 3>{c[0] * f[0], c[1] * f[1], c[2] * f[2]};
    });
}

RefImage clipper(const ReferenceInputs& in) {
    const std::vector<double> lo = paramVec(in, "MinColor", {0.2, 0.5, 0.3, 1.0});
    const std::vector<double> hi = paramVec(in, "MaxColor", {0.8, 0.9, 1.0, 1.0});
    return colourMap(in, [&](const Rgba& c, int, int, double, double) {
        std::array<double, 3> out{};
        for (int k = 0; k < 3; ++k) {
            out[k] = std::min(std::max(c[k], lo[k]), hi[k]); // Max wins an inverted range
        }
        return out;
    });
}

RefImage squisher(const ReferenceInputs& in) {
    const std::vector<double> lo = paramVec(in, "MinColor", {0.2, 0.5, 0.3, 1.0});
    const std::vector<double> hi = paramVec(in, "MaxColor", {0.8, 0.9, 1.0, 1.0});
    return colourMap(in, [&](const Rgba& c, int, int, double, double) {
        std::array<double, 3> out{};
        for (int k = 0; k < 3; ++k) {
            const double range = hi[k] - lo[k];
            if (std::fabs(range) < 1e-6) {
                out[k] = c[k] > lo[k] ? 1.0 : 0.0; // an empty range: the limit of a narrowing ramp, a step
            } else {
                out[k] = (std::min(std::max(c[k], lo[k]), hi[k]) - lo[k]) / range;
            }
        }
        return out;
    });
}

RefImage posterize(const ReferenceInputs& in) {
    const double g = std::max(param(in, "Gamma", 1.0), 1e-3);
    const double n = std::max(param(in, "Colors", 8.0), 1.0);
    return colourMap(in, [&](const Rgba& c, int, int, double, double) {
        std::array<double, 3> out{};
        for (int k = 0; k < 3; ++k) {
            // Negative values mirror positive ones: levels cut towards zero. From |c|^g n = 2^23 on, the
            // levels are finer than the shader's float precision: the channel is kept (the shader's rule; it
            // also keeps the power from overflowing).
            const double scaled = std::pow(std::fabs(c[k]), g) * n;
            if (scaled >= 8388608.0) {
                out[k] = c[k];
                continue;
            }
            const double level = std::floor(scaled) / n;
            out[k] = std::copysign(std::pow(level, 1.0 / g), c[k]);
        }
        return out;
    });
}

RefImage sepia2(const ReferenceInputs& in) {
    std::array<std::vector<double>, 3> m = {paramVec(in, "TintColor[0]", {0.299, 0.587, 0.184, 0.31}),
                                            paramVec(in, "TintColor[1]", {0.299, 0.587, 0.184, 0.17}),
                                            paramVec(in, "TintColor[2]", {0.299, 0.587, 0.184, -0.09})};
    return colourMap(in, [&](const Rgba& c, int, int, double, double) {
        std::array<double, 3> out{};
        for (int k = 0; k < 3; ++k) {
            out[k] =
                m[k][0] * c[0] + m[k][1] * c[1] + m[k][2] * c[2] + m[k][3]; // row k on the original colour
        }
        return out;
    });
}

std::array<double, 3> thermalBand(double i) {
    // Bands closed below; everything from 0.8 up is red.
    static const double bounds[6] = {0.1, 0.3, 0.5, 0.6, 0.7, 0.8};
    static const std::array<double, 3> colours[7] = {{0, 0, 0.5}, {0.5, 0.5, 1}, {0, 0.5, 0}, {0.5, 1, 0.5},
                                                     {1, 1, 0},   {1, 0.5, 0},   {1, 0, 0}};
    int b = 0;
    while (b < 6 && !(i < bounds[b])) {
        ++b;
    }
    return colours[b];
}

RefImage thermal(const ReferenceInputs& in) {
    const std::vector<double> l = paramVec(in, "LuminanceConvert", kTypoLuminance);
    return colourMap(in, [&](const Rgba& c, int, int, double, double) { return thermalBand(dot3(c, l)); });
}

RefImage crazyBars(const ReferenceInputs& in) {
    const double s = param(in, "ColorScaleY", 1.0);
    const double t = param(in, "Timer", 0.0);
    return colourMap(in, [&](const Rgba& c, int, int, double, double v) {
        // v = pixel height / target height: the pixel-coordinate formula, normalized.
        return std::array<double, 3>{c[0] * 2.0 * std::sin(1000.0 * s * v + t),
                                     c[1] * 2.0 * std::cos(2000.0 * s * v + t),
                                     c[2] * 2.0 * std::sin(3000.0 * s * v + t)};
    });
}

RefImage crazyColors(const ReferenceInputs& in) {
    const double t = param(in, "Timer", 0.0);
    const std::vector<double> sclX = paramVec(in, "ColorScaleX", {2, 2, 2});
    const std::vector<double> spdX = paramVec(in, "ColorSpeedX", {1, 1, 1});
    const std::vector<double> offX = paramVec(in, "ColorOffsetX", {10, 20, 30});
    const std::vector<double> sclY = paramVec(in, "ColorScaleY", {2, 2, 2});
    const std::vector<double> spdY = paramVec(in, "ColorSpeedY", {2, 2.5, 3});
    const std::vector<double> offY = paramVec(in, "ColorOffsetY", {10, 20, 30});
    return colourMap(in, [&](const Rgba& c, int, int, double u, double v) {
        const double yr = std::sin(v * offY[0] + t * spdY[0]) * sclY[0];
        const double yg = std::cos(v * offY[1] + t * spdY[1]) * sclY[1];
        const double yb = std::sin(v * offY[2] + t * spdY[2]) * sclY[2];
        const double xr = std::cos(u * offX[0] - t * spdX[0]) * sclX[0];
        const double xg = std::sin(u * offX[1] - t * spdX[1]) * sclX[1];
        const double xb = std::sin(u * offX[2] - t * spdX[2]) * sclX[2];
        return std::array<double, 3>{c[0] * yr * xr, c[1] * yg * xg, c[2] * yb * xb};
    });
}

RefImage tiles(const ReferenceInputs& in) {
    const double count = std::max(param(in, "Tiles", 64.0), 1e-3);
    const double edge = param(in, "EdgeWidth", 0.15);
    const std::vector<double> edgeColour = paramVec(in, "EdgeColor", {0.7, 0.7, 0.7});
    const double w = in.width;
    const double h = in.height;
    const double size = w / count; // square tiles, in pixels; Tiles of them across the width
    return colourMap(in, [&](const Rgba&, int x, int y, double, double) {
        const double px = x + 0.5;
        const double py = y + 0.5;
        const double bx = std::floor(px / size) * size;
        const double by = std::floor(py / size) * size;
        const double sx = (px - bx) / size;
        const double sy = (py - by) / size;
        const Rgba centre = sampleLinear(*in.source, (bx + 0.5 * size) / w, (by + 0.5 * size) / h);
        const bool lowerRight = sx > sy;
        const bool light = lowerRight && (sx < edge || sy < edge);            // the bottom band
        const bool dark = lowerRight && (sx > 1.0 - edge || sy > 1.0 - edge); // the right band
        std::array<double, 3> out{};
        for (int k = 0; k < 3; ++k) {
            const double bevel = 1.0 - edgeColour[k];
            out[k] = centre[k] + (light ? bevel : 0.0) - (dark ? bevel : 0.0);
        }
        return out;
    });
}

} // namespace

void registerPixelColorReferences(ReferenceRegistry& r) {
    r.add("ColorBlackAndWhite", blackAndWhite);
    r.add("ColorBleach", bleach);
    r.add("ColorBrighten", brighten);
    r.add("ColorFilter", colorFilter);
    r.add("ColorClipper", clipper);
    r.add("ColorSquisher", squisher);
    r.add("ColorPosterize", posterize);
    r.add("ColorSepia2", sepia2);
    r.add("ColorThermal", thermal);
    r.add("ColorCrazyBars", crazyBars);
    r.add("ColorCrazyColors", crazyColors);
    r.add("ColorTiles", tiles);
}

} // namespace ppfx::reference
