// Depth fog factors at known depths for each mode, the background, degenerate ranges and densities, and the
// blend.
#include "math/Fog.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace {

using ppfx::deferred::applyFog;
using ppfx::deferred::fogFactor;
using ppfx::deferred::FogMode;
using ppfx::deferred::FogParams;
using ppfx::deferred::normaliseFogDepth;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

FogParams linear(double start, double end) {
    return {FogMode::Linear, start, end, 1.0};
}
FogParams expo(double density) {
    return {FogMode::Exponential, 0.0, 1.0, density};
}
FogParams expo2(double density) {
    return {FogMode::ExponentialSquared, 0.0, 1.0, density};
}

TEST(DeferredMathFog, LinearKnownDepths) {
    const FogParams p = linear(0.2, 0.8);
    EXPECT_NEAR(fogFactor(0.5, p), 0.5, 1e-15);
    EXPECT_NEAR(fogFactor(0.35, p), 0.75, 1e-15);
    EXPECT_EQ(fogFactor(0.2, p), 1.0);
    EXPECT_EQ(fogFactor(0.8, p), 0.0);
    EXPECT_EQ(fogFactor(0.1, p), 1.0); // clamped
    EXPECT_EQ(fogFactor(0.95, p), 0.0);
}

TEST(DeferredMathFog, ExponentialKnownDepths) {
    // The original's defaults (exp, density 1) leave 1/e at the far plane: 63 % fog.
    EXPECT_NEAR(fogFactor(1.0), std::exp(-1.0), 1e-16);
    EXPECT_NEAR(fogFactor(1.0), 0.36787944117144233, 1e-16);
    EXPECT_NEAR(fogFactor(0.5, expo(2.0)), 0.36787944117144233, 1e-16);
    EXPECT_NEAR(fogFactor(0.25, expo(1.0)), 0.7788007830714049, 1e-16);
}

TEST(DeferredMathFog, ExponentialSquaredKnownDepths) {
    EXPECT_NEAR(fogFactor(1.0, expo2(1.0)), 0.36787944117144233, 1e-16);
    EXPECT_NEAR(fogFactor(0.5, expo2(2.0)), 0.36787944117144233, 1e-16);
    EXPECT_NEAR(fogFactor(0.5, expo2(1.0)), 0.7788007830714049, 1e-16); // e^-(0.25)
    EXPECT_NEAR(fogFactor(0.75, expo2(2.0)), std::exp(-2.25), 1e-16);
}

TEST(DeferredMathFog, BackgroundNeverFogged) {
    // Depth 0 is the cleared GBuffer: no fog in any mode, even with parameters that would fog depth 0.
    const std::vector<FogParams> params{linear(0.5, 0.2), linear(-1.0, -0.5), linear(0.0, 0.0),  expo(1e30),
                                        expo2(kInf),      expo(-3.0),         linear(kNan, kNan)};
    for (const FogParams& p : params) {
        for (const double d : {0.0, -0.0, -1.0, -kInf, kNan}) {
            EXPECT_EQ(fogFactor(d, p), 1.0) << d;
        }
    }
}

TEST(DeferredMathFog, EmptyLinearRangeIsAStepAtEnd) {
    for (const FogParams& p : {linear(0.5, 0.5), linear(0.7, 0.5), linear(1e30, 0.5)}) {
        EXPECT_EQ(fogFactor(0.49, p), 1.0);
        EXPECT_EQ(fogFactor(0.5, p), 0.0);
        EXPECT_EQ(fogFactor(0.51, p), 0.0);
        EXPECT_EQ(fogFactor(kInf, p), 0.0);
    }
    // A ramp that is tiny but not empty still ramps (no overflow to NaN at its ends).
    const FogParams tiny = linear(0.5, 0.5 + 1e-12);
    EXPECT_EQ(fogFactor(0.5, tiny), 1.0);
    EXPECT_NEAR(fogFactor(0.5 + 0.5e-12, tiny), 0.5, 1e-3);
    EXPECT_EQ(fogFactor(0.5 + 1e-12, tiny), 0.0);
    // A ramp over the whole float range: no overflow of end - start.
    EXPECT_NEAR(fogFactor(1.0, linear(-1e300, 1e300)), 0.5, 1e-12);
}

TEST(DeferredMathFog, DensityGuards) {
    for (const double density : {0.0, -1.0, -1e30, -kInf, kNan}) {
        for (const double d : {1e-30, 0.5, 1.0, 1e30, kInf}) {
            EXPECT_EQ(fogFactor(d, expo(density)), 1.0) << density << " " << d;
            EXPECT_EQ(fogFactor(d, expo2(density)), 1.0) << density << " " << d;
        }
    }
    // Overflowing exponents: full fog, no NaN.
    for (const double density : {1e30, 1e300, kInf}) {
        for (const double d : {1e-20, 0.5, 1.0, kInf}) {
            EXPECT_EQ(fogFactor(d, expo(density)), 0.0) << density << " " << d;
            EXPECT_EQ(fogFactor(d, expo2(density)), 0.0) << density << " " << d;
        }
    }
    // Tiny density x depth: hardly any fog, not 0 * Inf.
    EXPECT_NEAR(fogFactor(1e-40, expo(1e30)), 1.0, 1e-9);
    EXPECT_EQ(fogFactor(kInf, expo(1e-30)), 0.0);
}

TEST(DeferredMathFog, AlwaysInUnitIntervalAndNonIncreasingInDepth) {
    const std::vector<double> values{0.0, 1e-30, -1e-30, 0.3, 1.0, 1e30, -1e30, kInf, -kInf, kNan};
    for (const FogMode mode : {FogMode::Linear, FogMode::Exponential, FogMode::ExponentialSquared}) {
        for (const double a : values) {
            for (const double b : values) {
                const FogParams p{mode, a, b, b};
                for (const double d : values) {
                    const double f = fogFactor(d, p);
                    ASSERT_TRUE(f >= 0.0 && f <= 1.0) << f;
                }
                double previous = 1.0;
                for (double d = 1e-6; d < 1e6; d *= 1.1) {
                    const double f = fogFactor(d, p);
                    ASSERT_LE(f, previous)
                        << "mode " << static_cast<int>(mode) << " " << a << " " << b << " " << d;
                    previous = f;
                }
            }
        }
    }
}

TEST(DeferredMathFog, DepthNormalisationAndBlend) {
    EXPECT_EQ(normaliseFogDepth(250.0, 1000.0), 0.25);
    EXPECT_EQ(normaliseFogDepth(0.0, 1000.0), 0.0);
    EXPECT_EQ(normaliseFogDepth(kNan, 1000.0), 0.0);
    EXPECT_EQ(normaliseFogDepth(-3.0, 1000.0), 0.0);
    for (const double far : {0.0, -5.0, kNan}) {
        const double d = normaliseFogDepth(1.0, far);
        EXPECT_TRUE(std::isfinite(d) && d > 0.0) << far; // floored at FLT_MIN: very far, full fog, no NaN
        EXPECT_EQ(fogFactor(d), 0.0);
    }
    // dst' = (1 - f) fog.rgb + dst (1 - (1 - f) fog.a)
    const std::array<double, 3> dst{0.2, 0.4, 0.6};
    const std::array<double, 4> fog{0.5, 0.5, 0.5, 1.0};
    EXPECT_EQ(applyFog(dst, fog, 1.0), dst);
    EXPECT_EQ(applyFog(dst, fog, 0.0), (std::array<double, 3>{0.5, 0.5, 0.5}));
    const auto mid = applyFog(dst, {1.0, 0.0, 0.0, 0.5}, 0.25);
    EXPECT_NEAR(mid[0], 0.75 + 0.2 * 0.625, 1e-15);
    EXPECT_NEAR(mid[1], 0.4 * 0.625, 1e-15);
    EXPECT_NEAR(mid[2], 0.6 * 0.625, 1e-15);
}

} // namespace
