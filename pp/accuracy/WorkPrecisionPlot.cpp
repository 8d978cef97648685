#include "accuracy/WorkPrecisionPlot.h"

#include "accuracy/Canvas.h"

#include <algorithm>
#include <cmath>

namespace ppfx::accuracy {

namespace {

const Colour kInk = {30, 30, 30};
const Colour kGrid = {225, 225, 225};
const Colour kMinorTick = {120, 120, 120};
const Colour kWhite = {255, 255, 255};
constexpr int kErrorFloorExponent = -9;

struct FormatStyle {
    format::TextureFormat format;
    Colour colour;
    Marker marker;
};

const std::vector<FormatStyle>& styles() {
    static const std::vector<FormatStyle> s = {
        {format::TextureFormat::R8G8B8, {230, 120, 20}, Marker::Circle},
        {format::TextureFormat::R8G8B8A8, {150, 60, 180}, Marker::Square},
        {format::TextureFormat::R16G16B16A16F, {30, 110, 200}, Marker::Triangle},
        {format::TextureFormat::R32G32B32A32F, {20, 150, 70}, Marker::Diamond},
    };
    return s;
}

const FormatStyle& styleOf(format::TextureFormat f) {
    for (const FormatStyle& s : styles()) {
        if (s.format == f) {
            return s;
        }
    }
    return styles().front();
}

struct Axis {
    int lo = 0; // decades (exponents)
    int hi = 1;
    int pixelLo = 0;
    int pixelHi = 1;
    [[nodiscard]] double toPixel(double v) const {
        const double t = (std::log10(v) - lo) / (hi - lo);
        return pixelLo + t * (pixelHi - pixelLo);
    }
};

// Decades covering [lo, hi] (both positive), at least one.
void decades(double lo, double hi, int& a, int& b) {
    a = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    b = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    if (b <= a) {
        b = a + 1;
    }
}

} // namespace

std::string decadeLabel(int exponent) {
    if (exponent >= 0) {
        std::string s(static_cast<std::size_t>(exponent) + 1, '0');
        s.front() = '1';
        return s;
    }
    if (exponent >= -2) {
        std::string s(static_cast<std::size_t>(-exponent) + 2, '0'); // "0.1", "0.01"
        s[1] = '.';
        s.back() = '1';
        return s;
    }
    return std::string("1e") + std::to_string(exponent);
}

image::Image renderWorkPrecisionPlot(const std::vector<EffectFormatSummary>& points, const PlotOptions& o) {
    Canvas c(o.width, o.height, kWhite);
    const int left = 96;
    const int right = o.width - 210;
    const int top = 64;
    const int bottom = o.height - 72;

    double tMin = HUGE_VAL;
    double tMax = 0.0;
    double eMin = HUGE_VAL;
    double eMax = 0.0;
    for (const EffectFormatSummary& p : points) {
        if (p.wallMs > 0.0) {
            tMin = std::min(tMin, p.wallMs);
            tMax = std::max(tMax, p.wallMs);
        }
        if (p.worst.maxRel > 0.0 && std::isfinite(p.worst.maxRel)) {
            eMin = std::min(eMin, p.worst.maxRel);
            eMax = std::max(eMax, p.worst.maxRel);
        }
    }
    if (!(tMax > 0.0)) {
        tMin = 1.0;
        tMax = 10.0;
    }
    // The limits are always in view.
    eMin = std::min(eMin, 1e-5);
    eMax = std::max(eMax, 1e-2);
    Axis x;
    Axis y;
    decades(tMin, tMax, x.lo, x.hi);
    decades(eMin, eMax, y.lo, y.hi);
    // Below 1e-9 an error is double rounding: such points sit on the bottom edge.
    y.lo = std::max(y.lo, kErrorFloorExponent);
    x.pixelLo = left;
    x.pixelHi = right;
    y.pixelLo = bottom; // small errors at the bottom
    y.pixelHi = top;

    // Grid and ticks.
    for (int e = x.lo; e <= x.hi; ++e) {
        const double px = x.toPixel(std::pow(10.0, e));
        c.line(px, top, px, bottom, kGrid);
        c.line(px, bottom, px, bottom + 6, kInk);
        const std::string label = decadeLabel(e);
        c.text(static_cast<int>(px) - Canvas::textWidth(label, 2) / 2, bottom + 12, label, kInk, 2);
        if (e < x.hi) {
            for (int m = 2; m <= 9; ++m) {
                const double mx = x.toPixel(m * std::pow(10.0, e));
                c.line(mx, bottom, mx, bottom + 3, kMinorTick);
            }
        }
    }
    for (int e = y.lo; e <= y.hi; ++e) {
        const double py = y.toPixel(std::pow(10.0, e));
        c.line(left, py, right, py, kGrid);
        c.line(left - 6, py, left, py, kInk);
        const std::string label = decadeLabel(e);
        c.text(left - 10 - Canvas::textWidth(label, 2), static_cast<int>(py) - Canvas::textHeight(2) / 2,
               label, kInk, 2);
        if (e < y.hi) {
            for (int m = 2; m <= 9; ++m) {
                const double my = y.toPixel(m * std::pow(10.0, e));
                c.line(left - 3, my, left, my, kMinorTick);
            }
        }
    }
    // The limits.
    struct LimitLine {
        double value;
        Colour colour;
        std::string label;
    };
    const std::vector<LimitLine> limits = {
        {1.0 / 255.0, {110, 110, 110}, "1/255 (1 LSB)"},
        {1e-3, styleOf(format::TextureFormat::R16G16B16A16F).colour, "half limit 1e-3"},
        {1e-5, styleOf(format::TextureFormat::R32G32B32A32F).colour, "float limit 1e-5"},
    };
    for (const LimitLine& l : limits) {
        const double py = y.toPixel(l.value);
        c.line(left, py, right, py, l.colour, 1.0, 6);
        c.text(right - Canvas::textWidth(l.label) - 4, static_cast<int>(py) - Canvas::textHeight() - 3,
               l.label, l.colour);
    }
    // Frame.
    c.line(left, top, right, top, kInk);
    c.line(left, bottom, right, bottom, kInk);
    c.line(left, top, left, bottom, kInk);
    c.line(right, top, right, bottom, kInk);

    // Points: zero errors on the bottom axis, beyond the top clamped to it.
    for (const EffectFormatSummary& p : points) {
        if (!(p.wallMs > 0.0)) {
            continue;
        }
        const double px = x.toPixel(p.wallMs);
        double py = bottom;
        if (p.worst.maxRel > std::pow(10.0, y.lo)) {
            py = std::isfinite(p.worst.maxRel) ? y.toPixel(p.worst.maxRel) : top;
        }
        py = std::clamp(py, static_cast<double>(top), static_cast<double>(bottom));
        const FormatStyle& s = styleOf(p.format);
        c.marker(px, py, 4.5, s.marker, s.colour);
    }

    // Titles and labels.
    c.text(left, 14, o.title, kInk, 2);
    c.text(left, 38, o.subtitle, kInk, 1);
    const std::string xLabel = "run time per frame, ms (median wall time, glFinish to glFinish; log)";
    c.text((left + right) / 2 - Canvas::textWidth(xLabel) / 2, bottom + 42, xLabel, kInk);
    const std::string yLabel = "max relative error vs float64 (worst input; log)";
    c.textVertical(12, (top + bottom) / 2 - Canvas::textWidth(yLabel) / 2, yLabel, kInk);

    // Legend.
    int ly = top + 4;
    const int lx = right + 18;
    c.text(lx, ly, "TextureFormat", kInk, 1);
    ly += 18;
    for (const FormatStyle& s : styles()) {
        c.marker(lx + 6, ly + 7, 4.5, s.marker, s.colour);
        c.text(lx + 18, ly + 3, format::textureFormatName(s.format), kInk, 1);
        ly += 20;
    }
    ly += 10;
    for (const char* note : {"one point per effect", "and format; errors", "below 1e-9 (exact up",
                             "to rounding) sit on", "the bottom axis"}) {
        c.text(lx, ly, note, {90, 90, 90}, 1);
        ly += 12;
    }
    return c.toImage();
}

} // namespace ppfx::accuracy
