#include "accuracy/PrecisionAdvice.h"

#include "accuracy/ChainReference.h"
#include "image/Image.h"
#include "plan/ChainPlan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ppfx::accuracy {

namespace {

bool isEightBit(format::TextureFormat f) {
    return f == format::TextureFormat::R8G8B8 || f == format::TextureFormat::R8G8B8A8;
}

// A smooth ramp across the width in every colour channel (blue runs the other way), alpha 1: the gradient
// that shows banding first. Values as an 8-bit target stores them, in [0, 1].
reference::RefImage ramp() {
    reference::RefImage img =
        reference::RefImage::make(PrecisionAdvisor::kRampWidth, PrecisionAdvisor::kRampHeight);
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const double t = (x + 0.5) / img.width;
            img.at(x, y) = {t, 0.25 + 0.5 * t, 1.0 - t, 1.0};
        }
    }
    return img;
}

reference::RefImage roundedToEightBits(reference::RefImage img) {
    for (reference::Rgba& p : img.pixels) {
        for (double& v : p) {
            v = std::round(std::clamp(v, 0.0, 1.0) * 255.0) / 255.0;
        }
    }
    return img;
}

reference::RefImage roundedToHalf(reference::RefImage img) {
    for (reference::Rgba& p : img.pixels) {
        for (double& v : p) {
            v = image::halfToFloat(image::floatToHalf(static_cast<float>(v)));
        }
    }
    return img;
}

// Largest colour difference of two sRGB-encoded outputs, in 8-bit steps.
double maxSteps(const reference::RefImage& a, const reference::RefImage& b) {
    double worst = 0;
    for (std::size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const double d = std::fabs(a.pixels[i][c] - b.pixels[i][c]) * 255.0;
            worst = std::isnan(d) ? worst : std::max(worst, d);
        }
    }
    return worst;
}

} // namespace

PrecisionAdvisor::PrecisionAdvisor(const reference::ReferenceRegistry& references,
                                   const runtime::Registries& registries)
    : references_(references), registries_(registries) {}

std::optional<std::vector<IntermediateCost>>
PrecisionAdvisor::measure(const runtime::LoadedChain& chain) const {
    ChainReference reference(references_, registries_, 0);
    if (!reference.missingReferences(chain).empty()) {
        return std::nullopt;
    }
    const reference::RefImage exact = ramp();
    const reference::RefImage eight = roundedToEightBits(exact);
    const reference::RefImage half = roundedToHalf(exact);
    // The rest of the chain after pass k, up to pass j, on one of the three ramps: its output as an 8-bit
    // sRGB file would hold it, unrounded.
    auto runSuffix = [&](std::size_t k, std::size_t j,
                         const reference::RefImage& input) -> std::optional<reference::RefImage> {
        runtime::LoadedChain sub;
        sub.passes.assign(chain.passes.begin() + static_cast<std::ptrdiff_t>(k + 1),
                          chain.passes.begin() + static_cast<std::ptrdiff_t>(j + 1));
        Diagnostics quiet;
        plan::PlanOptions po;
        po.outputType = image::PixelType::U8;
        po.outputSpace = plan::Space::Srgb;
        po.dither = false;
        std::optional<plan::ChainPlan> p =
            plan::planChain(sub, input.width, input.height, image::Encoding::Srgb, po, quiet);
        if (!p) {
            return std::nullopt;
        }
        std::optional<ChainReferenceResult> r = reference.run(sub, *p, input, quiet);
        if (!r) {
            return std::nullopt;
        }
        return r->output;
    };
    std::vector<IntermediateCost> costs;
    const std::size_t n = chain.passes.size();
    for (std::size_t k = 0; k + 1 < n; ++k) {
        if (!isEightBit(chain.passes[k].format)) {
            continue;
        }
        IntermediateCost c;
        c.pass = static_cast<int>(k);
        const auto e = runSuffix(k, n - 1, exact);
        const auto q = runSuffix(k, n - 1, eight);
        const auto h = runSuffix(k, n - 1, half);
        if (!e || !q || !h) {
            continue; // a reference that refuses this part of the chain: no advice rather than a wrong one
        }
        c.eightBit = maxSteps(*e, *q);
        c.halfFloat = maxSteps(*e, *h);
        // Which pass makes the steps visible: the first whose own output already differs by more than the
        // limit (searched only when the chain's output does).
        if (c.eightBit > kLimitSteps) {
            for (std::size_t j = k + 1; j < n && c.amplifier < 0; ++j) {
                const auto ej = j + 1 == n ? e : runSuffix(k, j, exact);
                const auto qj = j + 1 == n ? q : runSuffix(k, j, eight);
                if (ej && qj && maxSteps(*ej, *qj) > kLimitSteps) {
                    c.amplifier = static_cast<int>(j);
                }
            }
        }
        costs.push_back(c);
    }
    return costs;
}

void PrecisionAdvisor::advise(const runtime::LoadedChain& chain, Diagnostics& diags) const {
    const std::optional<std::vector<IntermediateCost>> costs = measure(chain);
    if (!costs) {
        return;
    }
    for (const IntermediateCost& c : *costs) {
        if (c.eightBit <= kLimitSteps) {
            continue;
        }
        const runtime::LoadedPass& from = chain.passes[static_cast<std::size_t>(c.pass)];
        const int amp = c.amplifier >= 0 ? c.amplifier : static_cast<int>(chain.passes.size()) - 1;
        const runtime::LoadedPass& to = chain.passes[static_cast<std::size_t>(amp)];
        char numbers[160];
        std::snprintf(numbers, sizeof numbers,
                      "up to %.1f 8-bit steps at the output (%.2f with a half-float intermediate)",
                      c.eightBit, c.halfFloat);
        diags.warning("PPC030", to.def.location,
                      "precision: " + to.name() + " amplifies the 8-bit steps of " + from.name() +
                          "'s target (line " + std::to_string(from.def.location.line) +
                          "), which will band: " + numbers +
                          ", measured on the float64 references with a smooth ramp; give the chain a float "
                          "TextureFormat (R16G16B16A16F) or keep the 8-bit output dither on");
    }
}

} // namespace ppfx::accuracy
