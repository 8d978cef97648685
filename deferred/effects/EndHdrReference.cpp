// The float64 reference of ColorEndHDR (the library's EndHDR effect), written from the formulas of
// deferred/math (log-average, Reinhard) and reference §4.16 C (bloom), independent of the shaders:
//   Lavg  = the log-average of the source (math/Luminance.h), or AverageLuminance when not automatic
//   bloom = bright(tonemap(box-downscaled source)) blurred by BloomBlurPasses 13-tap Gaussians (sigma 2,
//           normalised), alternating horizontal and vertical, clamped at the edges
//   out   = clamp(tonemap(source) + BloomFactor * bilinear(bloom at the pixel), 0, 1), alpha likewise
#include "effects/DeferredClasses.h"
#include "math/Luminance.h"
#include "math/ToneMapping.h"

#include <algorithm>
#include <cmath>

namespace ppfx::deferred {

namespace {

using reference::ReferenceInputs;
using reference::RefImage;
using reference::Rgba;

RefImage boxDown(const RefImage& src, int w, int h) {
    RefImage out = RefImage::make(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const int x0 = x * src.width / w;
            const int y0 = y * src.height / h;
            const int x1 = std::max((x + 1) * src.width / w, x0 + 1);
            const int y1 = std::max((y + 1) * src.height / h, y0 + 1);
            Rgba sum{0, 0, 0, 0};
            for (int j = y0; j < y1; ++j) {
                for (int i = x0; i < x1; ++i) {
                    for (int k = 0; k < 4; ++k) {
                        sum[k] += src.at(i, j)[k];
                    }
                }
            }
            const double n = static_cast<double>((x1 - x0) * (y1 - y0));
            for (int k = 0; k < 4; ++k) {
                out.at(x, y)[k] = sum[k] / n;
            }
        }
    }
    return out;
}

RefImage gauss(const RefImage& src, int dx, int dy) {
    double w[13];
    double total = 0.0;
    for (int i = 0; i < 13; ++i) {
        w[i] = std::exp(-(i - 6.0) * (i - 6.0) / 8.0);
        total += w[i];
    }
    RefImage out = RefImage::make(src.width, src.height);
    for (int y = 0; y < src.height; ++y) {
        for (int x = 0; x < src.width; ++x) {
            Rgba sum{0, 0, 0, 0};
            for (int i = 0; i < 13; ++i) {
                const int sx = std::clamp(x + dx * (i - 6), 0, src.width - 1);
                const int sy = std::clamp(y + dy * (i - 6), 0, src.height - 1);
                for (int k = 0; k < 4; ++k) {
                    sum[k] += w[i] / total * src.at(sx, sy)[k];
                }
            }
            out.at(x, y) = sum;
        }
    }
    return out;
}

double clamp01(double v) {
    return v >= 0.0 ? std::min(v, 1.0) : 0.0; // NaN -> 0
}

RefImage endHdr(const ReferenceInputs& in) {
    const RefImage& src = *in.source;
    ToneMapParams tm;
    tm.key = reference::param(in, "Key", 0.72);
    tm.whiteLevel = reference::param(in, "WhiteLevel", 100.0);
    const bool automatic = reference::param(in, "AutomaticAverageLuminance", 1.0) != 0.0;
    // One frame: adaptation starts at the frame's own luminance, so it has no effect here.
    const double lavg =
        automatic ? logAverageLuminance(src).average : reference::param(in, "AverageLuminance", 0.02);
    const double factor = reference::param(in, "BloomFactor", 1.0);
    const double threshold = reference::param(in, "BloomBrightThreshold", 0.5);
    const int passes = static_cast<int>(reference::param(in, "BloomBlurPasses", 4.0));
    const double down = reference::param(in, "BloomDownscale", 8.0);
    const double d = down >= 1.0 ? down : 1.0;
    const int bw = std::max(1, static_cast<int>(std::min<double>(src.width, std::floor(src.width / d))));
    const int bh = std::max(1, static_cast<int>(std::min<double>(src.height, std::floor(src.height / d))));
    RefImage bloom = boxDown(src, bw, bh);
    for (Rgba& p : bloom.pixels) {
        const Rgb c = toneMap({p[0], p[1], p[2]}, lavg, tm);
        p = {std::max(0.0, c[0] - threshold), std::max(0.0, c[1] - threshold),
             std::max(0.0, c[2] - threshold), std::max(0.0, clamp01(p[3]) - threshold)};
    }
    for (int i = 0; i < passes; ++i) {
        bloom = i % 2 == 0 ? gauss(bloom, 1, 0) : gauss(bloom, 0, 1);
    }
    return reference::forEachPixel(in.width, in.height, [&](int x, int y, double u, double v) {
        const Rgba& p = src.at(x, y);
        const Rgb c = toneMap({p[0], p[1], p[2]}, lavg, tm);
        const Rgba b = reference::sampleLinear(bloom, u, v);
        Rgba out;
        for (int k = 0; k < 3; ++k) {
            out[k] = clamp01(c[k] + std::max(0.0, b[k] * factor));
        }
        out[3] = clamp01(clamp01(p[3]) + std::max(0.0, b[3] * factor));
        return out;
    });
}

} // namespace

void registerDeferredReferences(reference::ReferenceRegistry& registry) {
    registry.add("ColorEndHDR", endHdr);
}

} // namespace ppfx::deferred
