// Log-average luminance: the float64 exact value (known values, exclusions and their counts, the FP16 clamp,
// odd and tiny sizes) and the float32 simulation of the GPU reduction against it.
#include "math/Luminance.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <random>

namespace {

using ppfx::deferred::kLogLuminanceDelta;
using ppfx::deferred::kNeutralLuminance;
using ppfx::deferred::logAverageLuminance;
using ppfx::deferred::LogAverageLuminance;
using ppfx::deferred::reduceLogLuminanceLikeGpu;
using ppfx::reference::RefImage;
using ppfx::reference::Rgba;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The weights sum to 1, so a grey pixel's luminance is its value (to rounding).
Rgba grey(double l) {
    return {l, l, l, 1.0};
}

// HDR noise with luminance spread over 1e-5 .. 1e5 (log-uniform, a few above the FP16 clamp), values exactly
// representable in float so exact and simulated reductions see the same input; a few NaN, Inf and negative
// pixels.
RefImage randomHdr(int w, int h, std::uint64_t seed, bool withBad) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> logL(std::log(1e-5), std::log(1.5e5));
    std::uniform_real_distribution<double> tint(0.2, 1.0);
    std::uniform_int_distribution<int> rare(0, 999);
    RefImage img = RefImage::make(w, h);
    for (Rgba& p : img.pixels) {
        const double l = std::exp(logL(rng));
        for (int c = 0; c < 3; ++c) {
            p[c] = static_cast<double>(static_cast<float>(l * tint(rng)));
        }
        if (withBad) {
            const int r = rare(rng);
            if (r == 0) {
                p[1] = kNan;
            } else if (r == 1) {
                p[0] = kInf;
            } else if (r == 2) {
                p = {-0.5, 0.01, 0.01, 1.0};
            }
        }
    }
    return img;
}

TEST(DeferredMathLuminance, ConstantImageGivesItsLuminancePlusDelta) {
    for (const auto& [w, h] : {std::pair{1, 1}, {3, 1}, {1, 4097}, {17, 13}, {2, 2}}) {
        for (const double l : {0.0, 0.18, 1.0, 500.0}) {
            RefImage img = RefImage::make(w, h, grey(l));
            const LogAverageLuminance r = logAverageLuminance(img);
            EXPECT_EQ(r.counted, static_cast<std::uint64_t>(w) * h);
            EXPECT_NEAR(r.average, l + kLogLuminanceDelta, 1e-13 * (l + 1.0)) << w << "x" << h << " L=" << l;
            const LogAverageLuminance g = reduceLogLuminanceLikeGpu(img);
            EXPECT_EQ(g.counted, r.counted);
            EXPECT_NEAR(g.average, r.average, 2e-6 * r.average) << w << "x" << h << " L=" << l;
        }
    }
}

TEST(DeferredMathLuminance, KnownGeometricMeans) {
    // Two pixels: sqrt((a + d)(b + d)); luminance weights applied to a coloured pixel.
    RefImage two = RefImage::make(2, 1);
    two.at(0, 0) = grey(1.0);
    two.at(1, 0) = grey(100.0);
    EXPECT_NEAR(logAverageLuminance(two).average, std::sqrt((1.0 + 1e-4) * (100.0 + 1e-4)), 1e-12);
    RefImage red = RefImage::make(1, 1, {1.0, 0.0, 0.0, 1.0});
    EXPECT_NEAR(logAverageLuminance(red).average, 0.2125 + 1e-4, 1e-15);
    RefImage blue = RefImage::make(1, 1, {0.0, 0.0, 2.0, 0.0}); // alpha is ignored
    EXPECT_NEAR(logAverageLuminance(blue).average, 0.1442 + 1e-4, 1e-15);
}

TEST(DeferredMathLuminance, OddSizesCountEveryPixelOnce) {
    // 3x1 with a bright last column: the original's reduction drops it; the weighted reduction must not, and
    // must not weight it as a whole 2x2 block either.
    RefImage img = RefImage::make(3, 1, grey(1.0));
    img.at(2, 0) = grey(1000.0);
    const double exact = std::exp((2.0 * std::log(1.0 + 1e-4) + std::log(1000.0 + 1e-4)) / 3.0); // 10.0
    EXPECT_NEAR(logAverageLuminance(img).average, exact, 1e-12);
    const LogAverageLuminance g = reduceLogLuminanceLikeGpu(img);
    EXPECT_NEAR(g.average, exact, 1e-5);
    EXPECT_EQ(g.counted, 3u);
    // A long column: one bright pixel at the very end of 1x4097.
    RefImage col = RefImage::make(1, 4097, grey(1.0));
    col.at(0, 4096) = grey(1e4);
    const double exactCol = std::exp((4096.0 * std::log(1.0 + 1e-4) + std::log(1e4 + 1e-4)) / 4097.0);
    EXPECT_NEAR(logAverageLuminance(col).average, exactCol, 1e-13);
    EXPECT_NEAR(reduceLogLuminanceLikeGpu(col).average, exactCol, 2e-6);
}

TEST(DeferredMathLuminance, NonFiniteAndNegativePixelsAreExcludedAndCounted) {
    RefImage img = RefImage::make(4, 2, grey(0.5));
    img.at(0, 0) = {kNan, 0.0, 0.0, 1.0};
    img.at(1, 0) = {kInf, 1.0, 1.0, 1.0}; // e.g. FP16 overflow
    img.at(2, 0) = {0.0, -kInf, 0.0, 1.0};
    img.at(3, 0) = {kInf, -kInf, 0.0, 1.0}; // Inf - Inf in the dot product
    img.at(0, 1) = {-1.0, 0.1, 0.1, 1.0};   // negative light
    for (const LogAverageLuminance& r : {logAverageLuminance(img), reduceLogLuminanceLikeGpu(img)}) {
        EXPECT_EQ(r.counted, 3u);
        EXPECT_EQ(r.excludedNonFinite, 4u);
        EXPECT_EQ(r.excludedNegative, 1u);
        EXPECT_NEAR(r.average, 0.5 + 1e-4, 1e-6); // only the three grey pixels
    }
    // Slightly negative luminance is excluded too (the original's log(L + 1e-4) would take it, down to
    // -1e-4).
    RefImage small = RefImage::make(2, 1, grey(1.0));
    small.at(1, 0) = grey(-5e-5);
    EXPECT_EQ(logAverageLuminance(small).excludedNegative, 1u);
    EXPECT_NEAR(logAverageLuminance(small).average, 1.0 + 1e-4, 1e-15);
}

TEST(DeferredMathLuminance, BrightPixelsAreClampedToHalfMax) {
    RefImage img = RefImage::make(2, 1, grey(1e30));
    img.at(1, 0) = grey(65504.0);
    const LogAverageLuminance r = logAverageLuminance(img);
    EXPECT_EQ(r.counted, 2u);
    EXPECT_NEAR(r.average, 65504.0 + 1e-4, 1e-9);
    EXPECT_NEAR(reduceLogLuminanceLikeGpu(img).average, 65504.0, 65504.0 * 2e-6);
}

TEST(DeferredMathLuminance, NothingMeasurableGivesTheNeutralValue) {
    RefImage bad = RefImage::make(3, 3, {kNan, kNan, kNan, 1.0});
    RefImage empty;
    for (const RefImage* img : {&bad, &empty}) {
        for (const LogAverageLuminance& r : {logAverageLuminance(*img), reduceLogLuminanceLikeGpu(*img)}) {
            EXPECT_EQ(r.counted, 0u);
            EXPECT_EQ(r.average, kNeutralLuminance);
            EXPECT_EQ(r.logMean, 0.0);
        }
    }
    EXPECT_EQ(logAverageLuminance(bad).excludedNonFinite, 9u);
    EXPECT_EQ(reduceLogLuminanceLikeGpu(bad).excludedNonFinite, 9u);
}

TEST(DeferredMathLuminance, ExactMeanDoesNotDependOnPixelOrder) {
    // Compensated summation: reversing 2 Mpixel changes the mean by at most a rounding or two.
    RefImage img = randomHdr(1920, 1080, 7, false);
    const double forward = logAverageLuminance(img).logMean;
    std::reverse(img.pixels.begin(), img.pixels.end());
    EXPECT_NEAR(logAverageLuminance(img).logMean, forward, 4.0 * std::numeric_limits<double>::epsilon());
}

// The float32 GPU reduction against the float64 exact mean. Measured maximum |log-mean difference| over these
// images 4.8e-7 (at 1x1: one float rounding of a log near 8, 2^-24 * 8), bound 1e-6; the 2x2 levels add
// little since rounding errors of the weighted means do not accumulate beyond a few ulps of the mean. The
// counts must agree exactly.
TEST(DeferredMathLuminance, GpuReductionMatchesExactMean) {
    double worst = 0.0;
    std::uint64_t seed = 1;
    for (const auto& [w, h] : {std::pair{1, 1}, {3, 1}, {1, 4097}, {4097, 3}, {17, 13}, {1920, 1080}}) {
        for (const bool withBad : {false, true}) {
            const RefImage img = randomHdr(w, h, seed++, withBad);
            const LogAverageLuminance exact = logAverageLuminance(img);
            const LogAverageLuminance gpu = reduceLogLuminanceLikeGpu(img);
            EXPECT_EQ(gpu.counted, exact.counted) << w << "x" << h;
            EXPECT_EQ(gpu.excludedNonFinite, exact.excludedNonFinite) << w << "x" << h;
            EXPECT_EQ(gpu.excludedNegative, exact.excludedNegative) << w << "x" << h;
            const double d = std::fabs(gpu.logMean - exact.logMean);
            std::printf("[ measured ] %dx%d%s: |log-mean difference| %.3g, relative Lavg difference %.3g\n",
                        w, h, withBad ? " (with NaN/Inf/negative)" : "", d,
                        std::fabs(gpu.average - exact.average) / exact.average);
            worst = std::max(worst, d);
            EXPECT_LT(d, 1e-6) << w << "x" << h;
            EXPECT_LT(std::fabs(gpu.average - exact.average), 1e-6 * exact.average) << w << "x" << h;
        }
    }
    std::printf("[ measured ] worst |log-mean difference| %.3g\n", worst);
}

} // namespace
