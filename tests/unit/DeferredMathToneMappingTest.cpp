// Reinhard tone mapping and gamma: values worked out by hand from Reinhard et al.'s eqs. 2 and 4, the white
// point, monotonicity, both colour scalings, and finite output for every degenerate parameter.
#include "math/ToneMapping.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace {

using ppfx::deferred::ColourScaling;
using ppfx::deferred::gammaEncode;
using ppfx::deferred::reinhard;
using ppfx::deferred::Rgb;
using ppfx::deferred::toneMap;
using ppfx::deferred::toneMapLuminance;
using ppfx::deferred::ToneMapParams;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double lum(const Rgb& c) {
    return 0.2125 * c[0] + 0.7154 * c[1] + 0.0721 * c[2];
}

TEST(DeferredMathToneMapping, KnownValues) {
    // Eq. 4 without a white point is Ls / (1 + Ls).
    EXPECT_NEAR(reinhard(1.0, 1e30), 0.5, 1e-15);
    EXPECT_NEAR(reinhard(3.0, 1e30), 0.75, 1e-15);
    EXPECT_EQ(reinhard(0.0, 2.0), 0.0);
    // L = Lavg = 0.18, key 0.72, white 100: k = 4, Ls = 0.72, Lw = 400, Ld = 0.72 (1 + 0.72/160000) / 1.72.
    EXPECT_NEAR(toneMapLuminance(0.18, 0.18), 0.4186065348837209, 1e-15);
    // L = 1 at Lavg = 0.18: Ls = 4, Ld = 4 (1 + 4 / 160000) / 5 = 0.80002.
    EXPECT_NEAR(toneMapLuminance(1.0, 0.18), 0.80002, 1e-15);
}

TEST(DeferredMathToneMapping, WhiteLevelMapsToOne) {
    for (const double lavg : {1e-3, 0.18, 10.0, 5e4}) {
        for (const double white : {0.5, 1.0, 100.0, 1e4}) {
            for (const double key : {0.18, 0.72, 2.0}) {
                const ToneMapParams p{key, white, ColourScaling::LuminanceRatio};
                EXPECT_NEAR(toneMapLuminance(white, lavg, p), 1.0, 1e-14)
                    << lavg << " " << white << " " << key;
                EXPECT_LT(toneMapLuminance(white * 0.99, lavg, p), 1.0);
                EXPECT_GT(toneMapLuminance(white * 1.01, lavg, p), 1.0);
            }
        }
        EXPECT_NEAR(reinhard(lavg, lavg), 1.0, 1e-14);
    }
}

TEST(DeferredMathToneMapping, MonotonicInLuminance) {
    for (const double white : {1.0, 100.0, 1e-30, 1e30}) {
        const ToneMapParams p{0.72, white, ColourScaling::LuminanceRatio};
        double previous = toneMapLuminance(0.0, 0.18, p);
        EXPECT_EQ(previous, 0.0);
        for (double l = 1e-12; l < 1e12; l *= 1.05) {
            const double ld = toneMapLuminance(l, 0.18, p);
            ASSERT_TRUE(std::isfinite(ld)) << l;
            ASSERT_GT(ld, previous) << "L " << l << " white " << white;
            previous = ld;
        }
    }
}

TEST(DeferredMathToneMapping, LuminanceRatioKeepsChromaticityAndMapsLuminanceToLd) {
    const Rgb hdr{0.3, 0.2, 0.1};
    const double l = lum(hdr);
    const Rgb out = toneMap(hdr, 0.5);
    EXPECT_NEAR(lum(out), toneMapLuminance(l, 0.5), 1e-15);
    EXPECT_NEAR(out[0] / out[1], 1.5, 1e-14);
    EXPECT_NEAR(out[2] / out[1], 0.5, 1e-14);
    // The original multiplies by Ld itself [QUIRK]: rgb * Ld.
    const Rgb orig = toneMap(hdr, 0.5, {0.72, 100.0, ColourScaling::Original});
    const double ld = toneMapLuminance(l, 0.5);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(orig[c], hdr[c] * ld, 1e-15);
    }
    // Above white, channels clip at 1; black stays black (the L = 0 case needs no division).
    EXPECT_EQ(toneMap({1e6, 1e6, 1e6}, 0.18), (Rgb{1.0, 1.0, 1.0}));
    EXPECT_EQ(toneMap({0.0, 0.0, 0.0}, 0.18), (Rgb{0.0, 0.0, 0.0}));
    // Tiny luminance: Ld / L tends to k, no 0/0.
    const Rgb tiny = toneMap({1e-300, 1e-300, 1e-300}, 0.18);
    EXPECT_NEAR(tiny[0], 4.0 * 1e-300, 1e-310);
}

TEST(DeferredMathToneMapping, GuardsGiveFiniteOutput) {
    const std::vector<double> params{0.0, 1e-30, 1e30, -1.0, kNan, kInf, -kInf, 0.72};
    const std::vector<Rgb> colours{
        {0, 0, 0},    {1e-30, 0, 0}, {0.18, 0.18, 0.18}, {1e30, 1e30, 1e30}, {-1, -2, -3},
        {-1, 5, 0.5}, {kNan, 1, 1},  {kInf, 0, 0},       {1e300, 1e300, 0},  {3e38, 3e38, 3e38}};
    for (const double key : params) {
        for (const double white : params) {
            for (const double lavg : params) {
                for (const ColourScaling s : {ColourScaling::LuminanceRatio, ColourScaling::Original}) {
                    const ToneMapParams p{key, white, s};
                    for (const Rgb& c : colours) {
                        const Rgb out = toneMap(c, lavg, p);
                        for (const double v : out) {
                            ASSERT_TRUE(v >= 0.0 && v <= 1.0)
                                << v << " key " << key << " white " << white << " lavg " << lavg;
                        }
                        const double ld = toneMapLuminance(lum(c), lavg, p);
                        ASSERT_TRUE(std::isfinite(ld) && ld >= 0.0)
                            << ld << " key " << key << " white " << white << " lavg " << lavg;
                    }
                }
            }
        }
    }
}

TEST(DeferredMathToneMapping, DocumentedGuardValues) {
    // Lavg = 0 (or NaN, or negative) is the smallest measurable average, 1e-4.
    EXPECT_EQ(toneMapLuminance(0.01, 0.0), toneMapLuminance(0.01, 1e-4));
    EXPECT_EQ(toneMapLuminance(0.01, kNan), toneMapLuminance(0.01, 1e-4));
    EXPECT_EQ(toneMapLuminance(0.01, -3.0), toneMapLuminance(0.01, 1e-4));
    // key = 0: black.
    EXPECT_EQ(toneMap({5, 5, 5}, 0.18, {0.0, 100.0, ColourScaling::LuminanceRatio}), (Rgb{0, 0, 0}));
    // white = 0: everything that is not black burns out to white (the limit white -> 0+).
    EXPECT_EQ(toneMap({1e-3, 1e-3, 1e-3}, 0.18, {0.72, 0.0, ColourScaling::LuminanceRatio}), (Rgb{1, 1, 1}));
    // Negative channels count as 0: (-1, 0.5, 0.5) maps like (0, 0.5, 0.5) and its red stays 0.
    EXPECT_EQ(toneMap({-1, 0.5, 0.5}, 0.18), toneMap({0, 0.5, 0.5}, 0.18));
    EXPECT_EQ(toneMap({-1, 0.5, 0.5}, 0.18)[0], 0.0);
}

TEST(DeferredMathToneMapping, GammaEncode) {
    EXPECT_NEAR(gammaEncode(0.5), 0.7297400528407231, 1e-15);
    EXPECT_NEAR(gammaEncode(0.18, 2.2), 0.4586564468643811, 1e-15);
    EXPECT_EQ(gammaEncode(0.0), 0.0);
    EXPECT_EQ(gammaEncode(1.0), 1.0);
    EXPECT_EQ(gammaEncode(0.3, 1.0), 0.3);
    // gamma <= 0 or NaN: no correction.
    for (const double g : {0.0, -2.2, kNan, -kInf}) {
        EXPECT_EQ(gammaEncode(0.3, g), 0.3) << g;
    }
    // Input outside [0, 1]: clamped, never pow of a negative base.
    EXPECT_EQ(gammaEncode(-0.5), 0.0);
    EXPECT_EQ(gammaEncode(kNan), 0.0);
    EXPECT_EQ(gammaEncode(7.0), 1.0);
    for (const double g : {1e-30, 1e30, kInf}) {
        for (const double x : {0.0, 1e-30, 0.5, 1.0}) {
            const double v = gammaEncode(x, g);
            EXPECT_TRUE(v >= 0.0 && v <= 1.0) << x << " " << g;
        }
    }
    // Monotonic in x.
    double previous = -1.0;
    for (int i = 0; i <= 1000; ++i) {
        const double v = gammaEncode(i / 1000.0);
        ASSERT_GT(v, previous);
        previous = v;
    }
}

} // namespace
