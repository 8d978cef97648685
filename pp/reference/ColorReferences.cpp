// References of the per-pixel colour materials: ColorInverse, ColorMonochrome, ColorSepia, ColorEdgeDetect,
// ColorOldFilm. Formulas: pixellight-behaviour §3.3/§3.4, with alpha kept (docs/effects.md says why).
#include "reference/Reference.h"

#include <algorithm>
#include <cmath>

namespace ppfx::reference {

namespace {

double lerp(double a, double b, double t) {
    return a + (b - a) * t;
}

RefImage inverse(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        Rgba c = sampleLinear(*in.source, u, v);
        return Rgba{lerp(c[0], 1 - c[0], w), lerp(c[1], 1 - c[1], w), lerp(c[2], 1 - c[2], w), c[3]};
    });
}

RefImage monochrome(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const std::vector<double> l = paramVec(in, "LuminanceConvert", {0.2125, 0.7154, 0.0721});
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        Rgba c = sampleLinear(*in.source, u, v);
        const double y = c[0] * l[0] + c[1] * l[1] + c[2] * l[2];
        return Rgba{lerp(c[0], y, w), lerp(c[1], y, w), lerp(c[2], y, w), c[3]};
    });
}

RefImage sepia(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const double desat = param(in, "Desat", 0.5);
    const double toned = param(in, "Toned", 1.0);
    const std::vector<double> light = paramVec(in, "LightColor", {1.0, 0.9, 0.5});
    const std::vector<double> dark = paramVec(in, "DarkColor", {0.2, 0.05, 0.0});
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        Rgba c = sampleLinear(*in.source, u, v);
        double lit[3];
        for (int k = 0; k < 3; ++k) {
            lit[k] = light[k] * c[k];
        }
        const double grey = 0.3 * lit[0] + 0.59 * lit[1] + 0.11 * lit[2];
        Rgba out{0, 0, 0, c[3]};
        for (int k = 0; k < 3; ++k) {
            const double muted = lerp(lit[k], grey, desat);
            const double tone = lerp(dark[k], light[k], grey);
            out[k] = lerp(c[k], lerp(muted, tone, toned), w);
        }
        return out;
    });
}

RefImage edgeDetect(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const std::vector<double> l = paramVec(in, "LuminanceConvert", {0.2125, 0.7154, 0.0721});
    std::vector<std::pair<double, double>> kernel;
    for (int n = 0;; ++n) {
        const runtime::ParamValue* k = in.params->find("PixelKernel[" + std::to_string(n) + "]");
        if (k == nullptr) {
            break;
        }
        // Pixels of the sampled texture (SourceColor), as the runtime converts them.
        kernel.emplace_back(k->values[0] / in.source->width, k->values[1] / in.source->height);
    }
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        Rgba c = sampleLinear(*in.source, u, v);
        double sum[3] = {0, 0, 0};
        for (const auto& [du, dv] : kernel) {
            Rgba n = sampleLinear(*in.source, u + du, v + dv);
            for (int k = 0; k < 3; ++k) {
                sum[k] += (std::fabs(c[k] - n[k]) - 0.5) * 1.2 + 0.5;
            }
        }
        const double e = 5.0 * std::clamp(l[0] * sum[0] + l[1] * sum[1] + l[2] * sum[2], 0.0, 1.0);
        return Rgba{lerp(c[0], e, w), lerp(c[1], e, w), lerp(c[2], e, w), c[3]};
    });
}

double smoothstep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

RefImage oldFilm(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const double t = param(in, "Timer", 0.0);
    const double sp = param(in, "ScratchPos", 0.0);
    const double cs = param(in, "CenterS", 0.5);
    const double ct = param(in, "CenterT", 0.5);
    const RefImage& blips = in.textures.at("BlipsSampler");
    const RefImage& scratch = in.textures.at("ScratchSampler");
    const double tdx = in.width;
    const double tdy = in.height;
    const double shx = std::sin(150.0 * t) / 500.0;
    const double shy = std::sin(10.0 * t) / 500.0;
    const double bright = std::clamp(3.0 * std::sin(1.5 * t), 0.8, 1.0);
    const double bx = std::sin(30.0 * t) + std::cos(t);
    const double by = std::cos(20.0 * t) + std::sin(t);
    const double cx = cs * tdx;
    const double cy = ct * tdy;
    const double reach = 3.0 * cx * cx;
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba original = sampleLinear(*in.source, u, v);
        const Rgba c = sampleLinear(*in.source, u + shx, v + shy);
        const double grey = (c[0] + c[1] + c[2]) / 3.0;
        double film[3] = {grey * bright, grey * bright, 0.65 * grey * bright};
        const double dx = u * tdx - cx;
        const double dy = v * tdy - cy;
        const double vignette = 1.0 - smoothstep(0.0, reach, dx * dx + dy * dy);
        const Rgba b = sampleLinear(blips, 2.0 * u + bx, 2.0 * v + by, Address::Clamp);
        const Rgba s = sampleLinear(scratch, u, sp, Address::Repeat);
        Rgba out{0, 0, 0, original[3]};
        for (int k = 0; k < 3; ++k) {
            out[k] = lerp(original[k], film[k] * vignette * b[k] * s[k], w);
        }
        return out;
    });
}

} // namespace

void registerColorReferences(ReferenceRegistry& r) {
    r.add("ColorInverse", inverse);
    r.add("ColorMonochrome", monochrome);
    r.add("ColorSepia", sepia);
    r.add("ColorEdgeDetect", edgeDetect);
    r.add("ColorOldFilm", oldFilm);
}

} // namespace ppfx::reference
