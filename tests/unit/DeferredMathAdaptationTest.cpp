// Light adaptation: one step against the formula, N iterated frames against the closed form, and the guards
// on time step, rate and luminances.
#include "math/Adaptation.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace {

using ppfx::deferred::adaptationRateFromTimeConstant;
using ppfx::deferred::adaptLuminance;
using ppfx::deferred::adaptLuminanceOverFrames;
using ppfx::deferred::kDefaultAdaptationRate;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(DeferredMathAdaptation, OneStepIsTheFormula) {
    // Lad + (Lavg - Lad)(1 - exp(-dt * rate)), the original's default rate 0.5/s (time constant 2 s).
    EXPECT_EQ(kDefaultAdaptationRate, 0.5);
    const double dt = 1.0 / 60.0;
    EXPECT_NEAR(adaptLuminance(0.1, 2.0, dt), 0.1 + 1.9 * (1.0 - std::exp(-dt * 0.5)), 1e-15);
    // After one time constant (2 s in one step) 1 - 1/e of the way.
    EXPECT_NEAR(adaptLuminance(0.0, 1.0, 2.0), 1.0 - std::exp(-1.0), 1e-15);
    // Adapting down works the same way.
    EXPECT_NEAR(adaptLuminance(1.0, 0.0, 2.0), std::exp(-1.0), 1e-15);
}

TEST(DeferredMathAdaptation, IteratedFramesEqualClosedForm) {
    for (const double dt : {1.0 / 240.0, 1.0 / 60.0, 0.1, 1.0}) {
        for (const double rate : {0.05, 0.5, 4.0}) {
            for (const auto& [from, to] : {std::pair{0.02, 3.0}, {50.0, 1e-4}, {1.0, 1.0}, {1e-4, 6e4}}) {
                double lad = from;
                for (std::uint64_t n = 1; n <= 2000; ++n) {
                    lad = adaptLuminance(lad, to, dt, rate);
                    if (n == 1 || n == 10 || n == 100 || n == 600 || n == 2000) {
                        const double closed = adaptLuminanceOverFrames(from, to, dt, n, rate);
                        // And against the textbook closed form Lavg + (Lad - Lavg) e^(-N dt rate), which
                        // cancels (adapting 1e-4 -> 6e4 passes 12 with terms of 6e4), so only to rounding of
                        // the inputs.
                        const double textbook =
                            to + (from - to) * std::exp(-static_cast<double>(n) * dt * rate);
                        ASSERT_NEAR(closed, textbook, 1e-14 * (std::fabs(from) + std::fabs(to)));
                    }
                }
            }
        }
    }
}

TEST(DeferredMathAdaptation, ZeroOrNegativeTimeStepChangesNothing) {
    for (const double dt : {0.0, -0.016, -1e30, -kInf, kNan}) {
        EXPECT_EQ(adaptLuminance(0.3, 5.0, dt), 0.3) << dt;
        EXPECT_EQ(adaptLuminanceOverFrames(0.3, 5.0, dt, 100), 0.3) << dt;
    }
    // Zero frames, zero or negative rate: no change (negative rates would extrapolate away from Lavg).
    EXPECT_EQ(adaptLuminanceOverFrames(0.3, 5.0, 0.016, 0), 0.3);
    for (const double rate : {0.0, -0.5, -kInf, kNan}) {
        EXPECT_EQ(adaptLuminance(0.3, 5.0, 0.016, rate), 0.3) << rate;
        EXPECT_EQ(adaptLuminanceOverFrames(0.3, 5.0, 0.016, 1000, rate), 0.3) << rate;
    }
    // dt = 0 with an infinite rate is not 0 * Inf.
    EXPECT_EQ(adaptLuminance(0.3, 5.0, 0.0, kInf), 0.3);
}

TEST(DeferredMathAdaptation, HugeStepsReachTheTargetExactly) {
    for (const double dt : {1e3, 1e30, 1e308, kInf}) {
        EXPECT_EQ(adaptLuminance(0.3, 5.0, dt), 5.0) << dt;
        EXPECT_EQ(adaptLuminance(3e38, 1e-4, dt, 1e30), 1e-4) << dt;
        EXPECT_EQ(adaptLuminanceOverFrames(0.3, 5.0, dt, 1000000, 1e300), 5.0) << dt;
    }
    EXPECT_EQ(adaptLuminance(0.3, 5.0, 0.016, kInf), 5.0);
    // Extreme but finite luminances stay finite and between the two.
    const double v = adaptLuminance(1e300, 3e38, 0.5);
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_LE(v, 3.5e38);
}

TEST(DeferredMathAdaptation, TimeConstantConversion) {
    EXPECT_EQ(adaptationRateFromTimeConstant(2.0), 0.5);
    EXPECT_EQ(adaptationRateFromTimeConstant(0.0), kInf); // tau 0: instant
    EXPECT_EQ(adaptationRateFromTimeConstant(-1.0), kInf);
    EXPECT_EQ(adaptationRateFromTimeConstant(kInf), 0.0); // never
    EXPECT_EQ(adaptationRateFromTimeConstant(kNan), 0.0);
    EXPECT_EQ(adaptLuminance(0.3, 5.0, 0.016, adaptationRateFromTimeConstant(0.0)), 5.0);
    EXPECT_EQ(adaptLuminance(0.3, 5.0, 0.016, adaptationRateFromTimeConstant(kInf)), 0.3);
}

TEST(DeferredMathAdaptation, UnusableLuminances) {
    // First frame / corrupted state: take the current value.
    for (const double bad : {kNan, kInf, -1.0, -kInf}) {
        EXPECT_EQ(adaptLuminance(bad, 2.0, 0.016), 2.0) << bad;
        EXPECT_EQ(adaptLuminance(bad, 2.0, 0.0), 2.0) << bad;
        // A bad measurement keeps the adapted value.
        EXPECT_EQ(adaptLuminance(0.7, bad, 0.016), 0.7) << bad;
        // Neither: the neutral value, finite.
        EXPECT_EQ(adaptLuminance(bad, bad, 0.016), 1.0) << bad;
    }
    // Values above what an L32F target holds are clamped to FLT_MAX.
    EXPECT_EQ(adaptLuminance(1e300, 1e300, 0.016), static_cast<double>(std::numeric_limits<float>::max()));
}

} // namespace
