// The sRGB transfer curves: values from IEC 61966-2-1 computed independently (Python, double precision), the
// mirror extension to negative values, NaN handling and the round trip.
#include "image/Colour.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace {

using ppfx::image::linearToSrgb;
using ppfx::image::srgbToLinear;

TEST(ColourTest, SrgbToLinearKnownValues) {
    EXPECT_EQ(srgbToLinear(0.0), 0.0);
    EXPECT_NEAR(srgbToLinear(1.0), 1.0, 1e-15);
    EXPECT_NEAR(srgbToLinear(0.5), 0.21404114048223255, 1e-14);
    EXPECT_NEAR(srgbToLinear(0.25), 0.05087608817155679, 1e-14);
    EXPECT_NEAR(srgbToLinear(0.75), 0.5225215539683921, 1e-14);
    EXPECT_NEAR(srgbToLinear(0.2), 0.033104766570885055, 1e-14);
    // At and below the threshold the linear segment applies, not the power curve.
    EXPECT_NEAR(srgbToLinear(0.04045), 0.04045 / 12.92, 1e-16);
    EXPECT_NEAR(srgbToLinear(0.02), 0.02 / 12.92, 1e-16);
    // A 2.2 power would give 0.2176 here; the piecewise curve must not be confused with it.
    EXPECT_GT(std::fabs(srgbToLinear(0.5) - std::pow(0.5, 2.2)), 1e-3);
}

TEST(ColourTest, LinearToSrgbKnownValues) {
    EXPECT_EQ(linearToSrgb(0.0), 0.0);
    EXPECT_NEAR(linearToSrgb(1.0), 1.0, 1e-15);
    EXPECT_NEAR(linearToSrgb(0.18), 0.46135612950044164, 1e-14);
    EXPECT_NEAR(linearToSrgb(0.5), 0.7353569830524495, 1e-14);
    EXPECT_NEAR(linearToSrgb(0.001), 0.001 * 12.92, 1e-16);
    EXPECT_NEAR(linearToSrgb(0.0031308), 0.04045, 1e-7);
    // Above 1 the power segment continues (HDR values written to an integer file are clamped later, not
    // here).
    EXPECT_NEAR(linearToSrgb(2.0), 1.3532560461493863, 1e-14);
}

TEST(ColourTest, FloatVersionsMatchDouble) {
    for (int i = 0; i <= 1000; ++i) {
        const double v = i / 1000.0 * 1.5 - 0.25;
        const auto f = static_cast<float>(v);
        EXPECT_NEAR(srgbToLinear(f), srgbToLinear(static_cast<double>(f)), 1e-7) << "at " << v;
        EXPECT_NEAR(linearToSrgb(f), linearToSrgb(static_cast<double>(f)), 1e-7) << "at " << v;
    }
    EXPECT_NEAR(srgbToLinear(0.5f), 0.21404114f, 1e-7f);
    EXPECT_NEAR(linearToSrgb(0.18f), 0.46135613f, 1e-7f);
}

// The standard's constants leave the two segments slightly apart at the threshold (12.92 * 0.0031308 =
// 0.040449936, the power curve gives 0.0404499075 there), so within a window of about 7e-8 around the
// threshold the curves are not exact inverses. Everywhere else they are, to rounding.
constexpr double kThresholdEncoded = 0.04045;
constexpr double kWindow = 1e-7;

TEST(ColourTest, RoundTripOverUnitIntervalInDouble) {
    constexpr int kSteps = 100000;
    for (int i = 0; i <= kSteps; ++i) {
        const double e = static_cast<double>(i) / kSteps;
        if (std::fabs(e - kThresholdEncoded) < kWindow) {
            continue;
        }
        ASSERT_NEAR(linearToSrgb(srgbToLinear(e)), e, 1e-12) << "encoded " << e;
        const double l = e; // the same grid read as linear values
        if (std::fabs(l - 0.0031308) < kWindow) {
            continue;
        }
        ASSERT_NEAR(srgbToLinear(linearToSrgb(l)), l, 1e-12) << "linear " << l;
    }
}

TEST(ColourTest, ThresholdGapIsTiny) {
    // Pins the property documented above so a change of constants (e.g. to a continuous variant) is noticed.
    for (int i = -100; i <= 100; ++i) {
        const double e = kThresholdEncoded + i * 1e-9;
        EXPECT_NEAR(linearToSrgb(srgbToLinear(e)), e, 5e-8) << "encoded " << e;
    }
    const double below = 0.0031308;
    const double above = std::nextafter(below, 1.0);
    EXPECT_NEAR(linearToSrgb(above) - linearToSrgb(below), -2.85e-8, 1e-9);
}

TEST(ColourTest, OddSymmetry) {
    for (int i = 0; i <= 400; ++i) {
        const double v = i / 100.0; // 0..4, through both segments and above 1
        EXPECT_EQ(srgbToLinear(-v), -srgbToLinear(v)) << v;
        EXPECT_EQ(linearToSrgb(-v), -linearToSrgb(v)) << v;
        const auto f = static_cast<float>(v);
        EXPECT_EQ(srgbToLinear(-f), -srgbToLinear(f)) << v;
        EXPECT_EQ(linearToSrgb(-f), -linearToSrgb(f)) << v;
    }
    EXPECT_NEAR(srgbToLinear(-0.5), -0.21404114048223255, 1e-14);
    EXPECT_TRUE(std::signbit(srgbToLinear(-0.0)));
    EXPECT_TRUE(std::signbit(linearToSrgb(-0.0)));
}

TEST(ColourTest, MonotonicAwayFromThreshold) {
    double prevLinear = srgbToLinear(-2.0);
    double prevSrgb = linearToSrgb(-2.0);
    for (int i = 1; i <= 40000; ++i) {
        const double v = -2.0 + i * 1e-4;
        const double lin = srgbToLinear(v);
        const double enc = linearToSrgb(v);
        EXPECT_GT(lin, prevLinear) << v;
        if (std::fabs(std::fabs(v) - 0.0031308) > 1e-4) {
            EXPECT_GT(enc, prevSrgb) << v;
        }
        prevLinear = lin;
        prevSrgb = enc;
    }
}

TEST(ColourTest, NanAndInfinity) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(std::isnan(srgbToLinear(nan)));
    EXPECT_TRUE(std::isnan(linearToSrgb(nan)));
    EXPECT_TRUE(std::isnan(srgbToLinear(std::numeric_limits<float>::quiet_NaN())));
    EXPECT_TRUE(std::isnan(linearToSrgb(std::numeric_limits<float>::quiet_NaN())));
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(srgbToLinear(inf), inf);
    EXPECT_EQ(linearToSrgb(-inf), -inf);
}

} // namespace
