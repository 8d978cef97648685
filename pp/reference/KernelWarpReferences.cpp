// References of the kernel, warp and texture materials: ColorChalk, ColorDiagonalBlur, ColorEmbossed,
// ColorLaplaceSharpen, ColorSharpen, ColorPull, ColorRadialBlur, ColorWaves, ColorLayer, ColorASCIIUp16.
// Formulas: pixellight-behaviour §3.3 with our fixes (RadialBlur zooms about WarpPoint in pixels, Layer uses
// normalized screen coordinates, ASCII guards black cells) and decisions (docs/effects/*.md). Alpha is kept.
#include "reference/Reference.h"

#include <algorithm>
#include <cmath>

namespace ppfx::reference {

namespace {

double lerp(double a, double b, double t) {
    return a + (b - a) * t;
}

// Offsets of PixelKernel[0..] in normalized coordinates of the sampled texture, as the runtime fills
// TexelKernel for a sampler2D.
std::vector<std::pair<double, double>> texelKernel(const ReferenceInputs& in) {
    std::vector<std::pair<double, double>> out;
    for (int n = 0;; ++n) {
        const runtime::ParamValue* k = in.params->find("PixelKernel[" + std::to_string(n) + "]");
        if (k == nullptr) {
            break;
        }
        out.emplace_back(k->values[0] / in.source->width, k->values[1] / in.source->height);
    }
    return out;
}

std::vector<double> weights(const ReferenceInputs& in, std::size_t n) {
    std::vector<double> w;
    for (std::size_t i = 0; i < n; ++i) {
        w.push_back(param(in, "Weight[" + std::to_string(i) + "]", 0.0));
    }
    return w;
}

// The source at the pixel position (px, py) of the target (pixels from the lower-left).
Rgba atPixel(const ReferenceInputs& in, double px, double py) {
    return sampleLinear(*in.source, px / in.width, py / in.height);
}

RefImage chalk(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const std::vector<double> s = paramVec(in, "ColorScale", {10, 10});
    const auto k = texelKernel(in);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba c = sampleLinear(*in.source, u, v);
        const Rgba a = sampleLinear(*in.source, u + k[0].first, v + k[0].second);
        const Rgba b = sampleLinear(*in.source, u + k[1].first, v + k[1].second);
        Rgba out{0, 0, 0, c[3]};
        for (int i = 0; i < 3; ++i) {
            out[i] = lerp(c[i], c[i] - s[0] * a[i] + s[1] * b[i], w);
        }
        return out;
    });
}

RefImage diagonalBlur(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const double scale = param(in, "ColorScale", 5.0);
    const auto k = texelKernel(in);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba c = sampleLinear(*in.source, u, v);
        double sum[3] = {c[0], c[1], c[2]};
        for (const auto& [du, dv] : k) {
            const Rgba t = sampleLinear(*in.source, u + du, v + dv);
            for (int i = 0; i < 3; ++i) {
                sum[i] += t[i];
            }
        }
        Rgba out{0, 0, 0, c[3]};
        for (int i = 0; i < 3; ++i) {
            out[i] = lerp(c[i], scale != 0.0 ? sum[i] / scale : 0.0, w);
        }
        return out;
    });
}

RefImage embossed(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const std::vector<double> start = paramVec(in, "StartColor", {0.5, 0.5, 0.5});
    const std::vector<double> s = paramVec(in, "ColorScale", {2, 2});
    const auto k = texelKernel(in);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba c = sampleLinear(*in.source, u, v);
        const Rgba a = sampleLinear(*in.source, u + k[0].first, v + k[0].second);
        const Rgba b = sampleLinear(*in.source, u + k[1].first, v + k[1].second);
        double grey = 0;
        for (int i = 0; i < 3; ++i) {
            grey += (start[i] - s[0] * a[i] + s[1] * b[i]) / 3.0;
        }
        return Rgba{lerp(c[0], grey, w), lerp(c[1], grey, w), lerp(c[2], grey, w), c[3]};
    });
}

// Sum of Weight[i] * S(p + K_i): LaplaceSharpen adds it to c, Sharpen blends to it.
RefImage convolution(const ReferenceInputs& in, bool additive) {
    const double w = param(in, "EffectWeight", 1.0);
    const auto k = texelKernel(in);
    const std::vector<double> wt = weights(in, k.size());
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba c = sampleLinear(*in.source, u, v);
        double sum[3] = {0, 0, 0};
        for (std::size_t n = 0; n < k.size(); ++n) {
            const Rgba t = sampleLinear(*in.source, u + k[n].first, v + k[n].second);
            for (int i = 0; i < 3; ++i) {
                sum[i] += wt[n] * t[i];
            }
        }
        Rgba out{0, 0, 0, c[3]};
        for (int i = 0; i < 3; ++i) {
            out[i] = additive ? c[i] + w * sum[i] : lerp(c[i], sum[i], w);
        }
        return out;
    });
}

RefImage pull(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const std::vector<double> point = paramVec(in, "WarpPoint", {300, 300});
    const double scale = param(in, "WarpScale", -5.0);
    const double reach = 200.0 * param(in, "WarpDimension", 500.0) / 800.0;
    return forEachPixel(in.width, in.height, [&](int x, int y, double, double) {
        const double px = x + 0.5;
        const double py = y + 0.5;
        const Rgba c = atPixel(in, px, py);
        const double rx = px - point[0];
        const double ry = py - point[1];
        const double d = std::hypot(rx, ry);
        Rgba o = c;
        if (d < reach) {
            const double f = std::pow((reach - d) / reach / 1.5, 2.0) * scale;
            o = atPixel(in, px + rx * f, py + ry * f);
        }
        return Rgba{lerp(c[0], o[0], w), lerp(c[1], o[1], w), lerp(c[2], o[2], w), c[3]};
    });
}

RefImage radialBlur(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const std::vector<double> point = paramVec(in, "WarpPoint", {300, 300});
    const double start = param(in, "BlurStart", 1.0);
    const double width = param(in, "BlurWidth", -0.2);
    return forEachPixel(in.width, in.height, [&](int x, int y, double, double) {
        const double px = x + 0.5;
        const double py = y + 0.5;
        const Rgba c = atPixel(in, px, py);
        double mean[3] = {0, 0, 0};
        for (int i = 0; i < 14; ++i) {
            const double s = start + width * i / 13.0; // zoom factor of copy i about the point
            const Rgba t = atPixel(in, point[0] + (px - point[0]) * s, point[1] + (py - point[1]) * s);
            for (int k = 0; k < 3; ++k) {
                mean[k] += t[k] / 14.0;
            }
        }
        return Rgba{lerp(c[0], mean[0], w), lerp(c[1], mean[1], w), lerp(c[2], mean[2], w), c[3]};
    });
}

RefImage waves(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const double t = param(in, "Timer", 0.0);
    const std::vector<double> offset = paramVec(in, "Offset", {1, 1});
    const std::vector<double> speed = paramVec(in, "Speed", {10, 10});
    const std::vector<double> scale = paramVec(in, "Scale", {2, 2});
    return forEachPixel(in.width, in.height, [&](int x, int y, double, double) {
        const double px = x + 0.5;
        const double py = y + 0.5;
        const Rgba c = atPixel(in, px, py);
        const double qx = px + std::cos(py * offset[1] + t * speed[1]) * scale[1];
        const double qy = py + std::sin(px * offset[0] + t * speed[0]) * scale[0];
        const Rgba o = atPixel(in, qx, qy);
        return Rgba{lerp(c[0], o[0], w), lerp(c[1], o[1], w), lerp(c[2], o[2], w), c[3]};
    });
}

RefImage layer(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const std::vector<double> blend = paramVec(in, "Blend", {1, 1, 1, 1});
    const RefImage& map = in.textures.at("LayerMap");
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba c = sampleLinear(*in.source, u, v);
        // Stretched over the screen; the texture is stored bottom-up, so (u, v) shows it upright.
        const Rgba l = sampleLinear(map, u, v, Address::Clamp);
        const double t = blend[3] * l[3] * w;
        Rgba out{0, 0, 0, c[3]};
        for (int i = 0; i < 3; ++i) {
            out[i] = lerp(c[i], l[i] * blend[i], t);
        }
        return out;
    });
}

RefImage asciiUp16(const ReferenceInputs& in) {
    const double w = param(in, "EffectWeight", 1.0);
    const RefImage& atlas = in.textures.at("ASCII");
    const RefImage& scene = in.scene != nullptr ? *in.scene : *in.source;
    return forEachPixel(in.width, in.height, [&](int x, int y, double u, double v) {
        // The cell's colour: the down-filtered texel of the 16x16 block this pixel lies in.
        const Rgba& cell =
            in.source->at(std::min(x / 16, in.source->width - 1), std::min(y / 16, in.source->height - 1));
        const double lum = 0.3 * cell[0] + 0.59 * cell[1] + 0.11 * cell[2];
        const int slice = static_cast<int>(std::clamp(std::floor(256.0 * lum), 0.0, 255.0));
        const double glyph = atlas.at(16 * slice + x % 16, y % 16)[0];
        const double len = std::sqrt(cell[0] * cell[0] + cell[1] * cell[1] + cell[2] * cell[2]);
        const Rgba s = sampleLinear(scene, u, v);
        Rgba out{0, 0, 0, s[3]};
        for (int i = 0; i < 3; ++i) {
            const double dir = len > 1e-6 ? cell[i] / len : 1.0 / std::sqrt(3.0); // black: grey direction
            out[i] = lerp(s[i], glyph * 1.5 * dir, w);
        }
        return out;
    });
}

} // namespace

void registerKernelWarpReferences(ReferenceRegistry& r) {
    r.add("ColorChalk", chalk);
    r.add("ColorDiagonalBlur", diagonalBlur);
    r.add("ColorEmbossed", embossed);
    r.add("ColorLaplaceSharpen", [](const ReferenceInputs& in) { return convolution(in, true); });
    r.add("ColorSharpen", [](const ReferenceInputs& in) { return convolution(in, false); });
    r.add("ColorPull", pull);
    r.add("ColorRadialBlur", radialBlur);
    r.add("ColorWaves", waves);
    r.add("ColorLayer", layer);
    r.add("ColorASCIIUp16", asciiUp16);
}

} // namespace ppfx::reference
