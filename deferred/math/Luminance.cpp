#include "math/Luminance.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ppfx::deferred {

namespace {

enum class Sample { Counted, NonFinite, Negative };

// Neumaier's compensated sum: the mean of millions of logs stays correct to about one rounding.
struct CompensatedSum {
    double sum = 0.0;
    double carry = 0.0;
    void add(double v) {
        const double t = sum + v;
        carry += std::fabs(sum) >= std::fabs(v) ? (sum - t) + v : (v - t) + sum;
        sum = t;
    }
    [[nodiscard]] double value() const { return sum + carry; }
};

LogAverageLuminance finish(double logMean, std::uint64_t counted, std::uint64_t nonFinite,
                           std::uint64_t negative) {
    LogAverageLuminance r;
    r.counted = counted;
    r.excludedNonFinite = nonFinite;
    r.excludedNegative = negative;
    if (counted > 0) {
        r.logMean = logMean;
        r.average = std::exp(logMean);
    }
    return r;
}

// One GPU texel of the reduction: mean log of the valid pixels under it and the counts.
struct Texel {
    float mean = 0.0f;
    float valid = 0.0f;
    float nonFinite = 0.0f;
};

} // namespace

double luminance(const reference::Rgba& rgba) {
    return rgba[0] * kLuminanceWeights[0] + rgba[1] * kLuminanceWeights[1] + rgba[2] * kLuminanceWeights[2];
}

LogAverageLuminance logAverageLuminance(const reference::RefImage& img) {
    CompensatedSum sum;
    std::uint64_t counted = 0;
    std::uint64_t nonFinite = 0;
    std::uint64_t negative = 0;
    for (const reference::Rgba& p : img.pixels) {
        const double l = luminance(p);
        // A NaN channel makes l NaN and an Inf channel makes l Inf or NaN, so testing l covers the channels.
        if (!std::isfinite(l)) {
            ++nonFinite;
        } else if (l < 0.0) {
            ++negative;
        } else {
            sum.add(std::log(kLogLuminanceDelta + std::min(l, kMaxLuminance)));
            ++counted;
        }
    }
    const double mean = counted > 0 ? sum.value() / static_cast<double>(counted) : 0.0;
    return finish(mean, counted, nonFinite, negative);
}

LogAverageLuminance reduceLogLuminanceLikeGpu(const reference::RefImage& img) {
    const std::uint64_t total = static_cast<std::uint64_t>(img.width > 0 ? img.width : 0) *
                                static_cast<std::uint64_t>(img.height > 0 ? img.height : 0);
    if (total == 0) {
        return finish(0.0, 0, 0, 0);
    }
    const auto wF = static_cast<float>(kLuminanceWeights[0]);
    const auto wG = static_cast<float>(kLuminanceWeights[1]);
    const auto wB = static_cast<float>(kLuminanceWeights[2]);
    const auto delta = static_cast<float>(kLogLuminanceDelta);
    const auto maxL = static_cast<float>(kMaxLuminance);

    // Pass 0: log of each pixel, 2x2 blocks into a ceil-halved target.
    int w = (img.width + 1) / 2;
    int h = (img.height + 1) / 2;
    std::vector<Texel> level(static_cast<std::size_t>(w) * h);
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            float sum = 0.0f;
            float count = 0.0f;
            float bad = 0.0f;
            for (int k = 0; k < 4; ++k) {
                const int x = 2 * i + (k & 1);
                const int y = 2 * j + (k >> 1);
                if (x >= img.width || y >= img.height) {
                    continue;
                }
                const reference::Rgba& p = img.at(x, y);
                const auto r = static_cast<float>(p[0]);
                const auto g = static_cast<float>(p[1]);
                const auto b = static_cast<float>(p[2]);
                const float l = r * wF + g * wG + b * wB;
                if (!std::isfinite(r) || !std::isfinite(g) || !std::isfinite(b) || !std::isfinite(l)) {
                    bad += 1.0f;
                } else if (l >= 0.0f) {
                    sum += std::log(delta + std::min(l, maxL));
                    count += 1.0f;
                }
            }
            level[static_cast<std::size_t>(j) * w + i] = {count > 0.0f ? sum / count : 0.0f, count, bad};
        }
    }

    // Weighted 2x2 reductions until one texel is left.
    while (w > 1 || h > 1) {
        const int nw = (w + 1) / 2;
        const int nh = (h + 1) / 2;
        std::vector<Texel> next(static_cast<std::size_t>(nw) * nh);
        for (int j = 0; j < nh; ++j) {
            for (int i = 0; i < nw; ++i) {
                float weighted = 0.0f;
                float count = 0.0f;
                float bad = 0.0f;
                for (int k = 0; k < 4; ++k) {
                    const int x = 2 * i + (k & 1);
                    const int y = 2 * j + (k >> 1);
                    if (x >= w || y >= h) {
                        continue;
                    }
                    const Texel& t = level[static_cast<std::size_t>(y) * w + x];
                    weighted += t.valid * t.mean;
                    count += t.valid;
                    bad += t.nonFinite;
                }
                next[static_cast<std::size_t>(j) * nw + i] = {count > 0.0f ? weighted / count : 0.0f, count,
                                                              bad};
            }
        }
        level = std::move(next);
        w = nw;
        h = nh;
    }

    const Texel& t = level.front();
    const auto counted = static_cast<std::uint64_t>(t.valid);
    const auto nonFinite = static_cast<std::uint64_t>(t.nonFinite);
    const std::uint64_t negative = total - std::min(total, counted + nonFinite);
    LogAverageLuminance r = finish(static_cast<double>(t.mean), counted, nonFinite, negative);
    if (counted > 0) {
        r.average = static_cast<double>(std::exp(t.mean)); // the GPU's exp, in float
    }
    return r;
}

} // namespace ppfx::deferred
