// References of the filter, bloom, tone-map and combine materials (pixellight-behaviour §3.3, with the
// decisions of docs/effects/Blur.md and its siblings). Every pass sees real targets of the scaled size: the
// target has in.width x in.height pixels and reads SourceColor / SceneColor at the normalized centre of each
// pixel.
#include "reference/Reference.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace ppfx::reference {

namespace {

using Offsets = std::vector<std::pair<double, double>>;

double lerp(double a, double b, double t) {
    return a + (b - a) * t;
}

// PixelKernel[0..n-1] in normalized units of the sampled texture, as the runtime converts them.
Offsets kernel(const ReferenceInputs& in, const RefImage& sampled) {
    Offsets out;
    for (int n = 0;; ++n) {
        const runtime::ParamValue* k = in.params->find("PixelKernel[" + std::to_string(n) + "]");
        if (k == nullptr) {
            return out;
        }
        out.emplace_back(k->values[0] / sampled.width, k->values[1] / sampled.height);
    }
}

std::vector<double> array(const ReferenceInputs& in, const std::string& name) {
    std::vector<double> out;
    for (int n = 0;; ++n) {
        const runtime::ParamValue* v = in.params->find(name + "[" + std::to_string(n) + "]");
        if (v == nullptr) {
            return out;
        }
        out.insert(out.end(), v->values.begin(), v->values.end());
    }
}

// The texel whose area holds the centre of target pixel i: floor((i + 0.5) * size / target), exactly.
int nearestIndex(int i, int size, int target) {
    return std::min(static_cast<int>((2LL * i + 1) * size / (2LL * target)), size - 1);
}

const Rgba& nearest(const RefImage& img, int x, int y, int w, int h) {
    return img.at(nearestIndex(x, img.width, w), nearestIndex(y, img.height, h));
}

// Mean of the kernel's bilinear taps: a box filter over s x s texels for the shipped kernels.
RefImage downFilter(const ReferenceInputs& in) {
    const Offsets k = kernel(in, *in.source);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        Rgba sum{0, 0, 0, 0};
        for (const auto& [du, dv] : k) {
            const Rgba t = sampleLinear(*in.source, u + du, v + dv);
            for (int c = 0; c < 4; ++c) {
                sum[c] += t[c];
            }
        }
        for (double& s : sum) {
            s /= static_cast<double>(k.size());
        }
        return sum;
    });
}

// BloomScale * sum of BlurWeight[i] * S(p + K_i), all four channels.
RefImage blur(const ReferenceInputs& in) {
    const Offsets k = kernel(in, *in.source);
    const std::vector<double> w = array(in, "BlurWeight");
    const double scale = param(in, "BloomScale", 1.0);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        Rgba sum{0, 0, 0, 0};
        for (std::size_t i = 0; i < k.size(); ++i) {
            const Rgba t = sampleLinear(*in.source, u + k[i].first, v + k[i].second);
            for (int c = 0; c < 4; ++c) {
                sum[c] += w[i] * t[c];
            }
        }
        for (double& s : sum) {
            s *= scale;
        }
        return sum;
    });
}

// mix(Sc, S, EffectWeight) with both read at the pixel's normalized position: bilinear magnification.
RefImage upFilter(const ReferenceInputs& in) {
    const double ew = param(in, "EffectWeight", 1.0);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba s = sampleLinear(*in.source, u, v);
        const Rgba sc = sampleLinear(*in.scene, u, v);
        Rgba out{};
        for (int c = 0; c < 4; ++c) {
            out[c] = lerp(sc[c], s[c], ew);
        }
        return out;
    });
}

// Up4: the same with nearest texels (blocks).
RefImage up4(const ReferenceInputs& in) {
    const double ew = param(in, "EffectWeight", 1.0);
    return forEachPixel(in.width, in.height, [&](int x, int y, double, double) {
        const Rgba& s = nearest(*in.source, x, y, in.width, in.height);
        const Rgba& sc = nearest(*in.scene, x, y, in.width, in.height);
        Rgba out{};
        for (int c = 0; c < 4; ++c) {
            out[c] = lerp(sc[c], s[c], ew);
        }
        return out;
    });
}

// Down4: point sampling.
RefImage down4(const ReferenceInputs& in) {
    return forEachPixel(in.width, in.height, [&](int x, int y, double, double) {
        return nearest(*in.source, x, y, in.width, in.height);
    });
}

// Scene + EffectWeight * glow; the scene's alpha.
RefImage combineAdd(const ReferenceInputs& in) {
    const double ew = param(in, "EffectWeight", 1.0);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba s = sampleLinear(*in.source, u, v);
        const Rgba sc = sampleLinear(*in.scene, u, v);
        return Rgba{lerp(sc[0], sc[0] + s[0], ew), lerp(sc[1], sc[1] + s[1], ew),
                    lerp(sc[2], sc[2] + s[2], ew), sc[3]};
    });
}

RefImage combineMul(const ReferenceInputs& in) {
    const double ew = param(in, "EffectWeight", 1.0);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba s = sampleLinear(*in.source, u, v);
        const Rgba sc = sampleLinear(*in.scene, u, v);
        return Rgba{lerp(sc[0], sc[0] * s[0], ew), lerp(sc[1], sc[1] * s[1], ew),
                    lerp(sc[2], sc[2] * s[2], ew), sc[3]};
    });
}

// The bright-pass curve of one channel, negatives as 0, with the documented guards.
struct BrightCurve {
    double gain;  // MiddleGray / (Luminance + 0.001)
    double white; // WhiteCutoff^2

    explicit BrightCurve(const ReferenceInputs& in) {
        gain = param(in, "MiddleGray", 0.18) / std::max(param(in, "Luminance", 0.08) + 0.001, 1e-6);
        const double wc = param(in, "WhiteCutoff", 0.8);
        white = std::max(wc * wc, 1e-12);
    }
    [[nodiscard]] double operator()(double c) const {
        const double x = std::max(c, 0.0) * gain;
        const double y = std::min(std::max(x * (1.0 + x / white) - 5.0, 0.0), 1e30);
        return y / (10.0 + y);
    }
};

RefImage brightPass(const ReferenceInputs& in) {
    const BrightCurve curve(in);
    const double ew = param(in, "EffectWeight", 1.0);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba c = sampleLinear(*in.source, u, v);
        return Rgba{lerp(c[0], curve(c[0]), ew), lerp(c[1], curve(c[1]), ew), lerp(c[2], curve(c[2]), ew),
                    c[3]};
    });
}

// BrightGlowPass: the curve times (1 - alpha), alpha 1.
RefImage brightGlowPass(const ReferenceInputs& in) {
    const BrightCurve curve(in);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba c = sampleLinear(*in.source, u, v);
        const double mask = std::clamp(1.0 - c[3], 0.0, 1.0);
        return Rgba{curve(c[0]) * mask, curve(c[1]) * mask, curve(c[2]) * mask, 1.0};
    });
}

// max(0, h - DeFog * Fog) * 2^Exposure, to the power GammaLevel; powers of 0 and overflow as documented.
struct ToneCurve {
    double exposure;
    double gamma;
    double defog;
    std::vector<double> fog;
    static constexpr double kBig = 3.0e38;

    explicit ToneCurve(const ReferenceInputs& in)
        : exposure(std::exp2(std::min(param(in, "ExposureLevel", 1.0), 127.0))),
          gamma(param(in, "GammaLevel", 1.0)), defog(param(in, "DeFogLevel", 0.0)),
          fog(paramVec(in, "FogColor", {1.0, 1.0, 1.0})) {}

    [[nodiscard]] double operator()(double h, int channel) const {
        const double x =
            std::min(std::max(h - defog * fog[static_cast<std::size_t>(channel)], 0.0) * exposure, kBig);
        if (x > 0.0) {
            return std::min(std::pow(x, gamma), kBig);
        }
        return gamma > 0.0 ? 0.0 : 1.0;
    }
};

RefImage toneMap(const ReferenceInputs& in) {
    const ToneCurve curve(in);
    const double ew = param(in, "EffectWeight", 1.0);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba c = sampleLinear(*in.source, u, v);
        Rgba out{0, 0, 0, c[3]};
        for (int k = 0; k < 3; ++k) {
            out[k] = lerp(c[k], curve(c[k], k), ew);
        }
        return out;
    });
}

// BloomHDR: the tone curve of scene + bilinearly magnified bloom (the original's double filtering fixed).
RefImage bloomHdr(const ReferenceInputs& in) {
    const ToneCurve curve(in);
    const double ew = param(in, "EffectWeight", 1.0);
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba sc = sampleLinear(*in.scene, u, v);
        const Rgba b = sampleLinear(*in.source, u, v);
        Rgba out{0, 0, 0, sc[3]};
        for (int k = 0; k < 3; ++k) {
            out[k] = lerp(sc[k], curve(sc[k] + b[k], k), ew);
        }
        return out;
    });
}

// Forward-renderer depth of field: the scene's alpha is the blur factor.
RefImage depthOfField(const ReferenceInputs& in) {
    const double ew = param(in, "EffectWeight", 1.0);
    const std::vector<double> taps = array(in, "PoissonTap");
    return forEachPixel(in.width, in.height, [&](int, int, double u, double v) {
        const Rgba centre = sampleLinear(*in.scene, u, v);
        const double factor = std::clamp(centre[3], 0.0, 1.0); // the blur factor
        const double r = std::fabs(factor * 10.0 - 5.0);       // target pixels
        double sum[3] = {0, 0, 0};
        double weights = 0.0;
        for (std::size_t i = 0; i + 1 < taps.size(); i += 2) {
            const double dx = taps[i] * r / in.width;
            const double dy = taps[i + 1] * r / in.height;
            const Rgba lo = sampleLinear(*in.source, u + 0.4 * dx, v + 0.4 * dy);
            const Rgba hi = sampleLinear(*in.scene, u + dx, v + dy);
            const double t = std::fabs(2.0 * std::clamp(hi[3], 0.0, 1.0) - 1.0);
            Rgba tap{};
            for (int c = 0; c < 4; ++c) {
                tap[c] = lerp(hi[c], lo[c], t);
            }
            const double ta = std::clamp(tap[3], 0.0, 1.0);
            const double w = ta >= factor ? 1.0 : std::fabs(2.0 * ta - 1.0);
            for (int c = 0; c < 3; ++c) {
                sum[c] += w * tap[c];
            }
            weights += w;
        }
        Rgba out{0, 0, 0, centre[3]};
        for (int c = 0; c < 3; ++c) {
            const double blurred = weights > 1e-6 ? sum[c] / weights : centre[c];
            out[c] = lerp(centre[c], blurred, ew);
        }
        return out;
    });
}

} // namespace

void registerBlurReferences(ReferenceRegistry& r) {
    for (const char* name : {"ColorDownFilter4", "ColorDownFilter8", "ColorDownFilter16"}) {
        r.add(name, downFilter);
    }
    for (const char* name : {"ColorGBlurH", "ColorGBlurV", "ColorBloomH", "ColorBloomV"}) {
        r.add(name, blur);
    }
    r.add("ColorUpFilter4", upFilter);
    r.add("ColorUp4", up4);
    r.add("ColorDown4", down4);
    r.add("ColorCombine4", combineAdd);
    r.add("ColorCombine8", combineAdd);
    r.add("ColorCombineMul", combineMul);
    r.add("ColorBrightPass", brightPass);
    r.add("ColorBrightGlowPass", brightGlowPass);
    r.add("ColorToneMap", toneMap);
    r.add("ColorBloomHDR4", bloomHdr);
    r.add("ColorDepthOfField", depthOfField);
}

} // namespace ppfx::reference
