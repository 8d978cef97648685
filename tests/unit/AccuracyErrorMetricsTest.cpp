// The accuracy report's error measures on images whose errors are known by hand: max abs, RMSE, max relative
// (|d| / max(1, |ref|)), PSNR (peak 1) in the working space, and the 8-bit output's error in LSBs.
#include "accuracy/ErrorMetrics.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace {

using namespace ppfx;
using reference::RefImage;

RefImage image2(reference::Rgba a, reference::Rgba b) {
    RefImage r = RefImage::make(2, 1);
    r.at(0, 0) = a;
    r.at(1, 0) = b;
    return r;
}

TEST(AccuracyErrorMetricsTest, KnownDifferences) {
    // Differences 0, 0.25, 0 and 1, 0, 0; the 1 is against a reference of 4, so relatively 0.25.
    const RefImage gpu = image2({0.5, 0.25, 1.0, 1.0}, {5.0, 0.0, 0.0, 0.7});
    const RefImage ref = image2({0.5, 0.5, 1.0, 1.0}, {4.0, 0.0, 0.0, 1.0});
    const accuracy::ErrorMetrics e = accuracy::workingError(gpu, ref, 3);
    EXPECT_DOUBLE_EQ(e.maxAbs, 1.0);
    EXPECT_DOUBLE_EQ(e.maxRel, 0.25);
    EXPECT_DOUBLE_EQ(e.rmse, std::sqrt((0.0625 + 1.0) / 6.0));
    EXPECT_NEAR(e.psnr, 7.5182, 1e-4); // 10 log10(6 / 1.0625)
    EXPECT_EQ(e.samples, 6u);
    EXPECT_EQ(e.nonFinite, 0u);
}

TEST(AccuracyErrorMetricsTest, AlphaCountsOnlyWithFourChannels) {
    const RefImage gpu = image2({0.5, 0.5, 0.5, 0.2}, {0.5, 0.5, 0.5, 1.0});
    const RefImage ref = image2({0.5, 0.5, 0.5, 1.0}, {0.5, 0.5, 0.5, 1.0});
    EXPECT_EQ(accuracy::workingError(gpu, ref, 3).maxAbs, 0.0);
    EXPECT_TRUE(std::isinf(accuracy::workingError(gpu, ref, 3).psnr)); // identical: +inf dB
    EXPECT_DOUBLE_EQ(accuracy::workingError(gpu, ref, 4).maxAbs, 0.8);
    EXPECT_NEAR(accuracy::workingError(gpu, ref, 4).rmse, std::sqrt(0.64 / 8.0), 1e-15);
}

TEST(AccuracyErrorMetricsTest, NonFiniteOnOneSideIsAnInfiniteError) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    // Both NaN, or the same infinity: equal.
    const accuracy::ErrorMetrics same = accuracy::workingError(image2({nan, inf, 0, 1}, {0, 0, 0, 1}),
                                                               image2({nan, inf, 0, 1}, {0, 0, 0, 1}), 3);
    EXPECT_EQ(same.nonFinite, 0u);
    EXPECT_EQ(same.maxAbs, 0.0);
    const accuracy::ErrorMetrics bad = accuracy::workingError(image2({nan, 0, 0, 1}, {0, -inf, 0, 1}),
                                                              image2({0, 0, 0, 1}, {0, inf, 0, 1}), 3);
    EXPECT_EQ(bad.nonFinite, 2u);
    EXPECT_TRUE(std::isinf(bad.maxAbs));
    EXPECT_TRUE(std::isinf(bad.maxRel));
    EXPECT_TRUE(std::isinf(bad.rmse));
    EXPECT_LT(bad.psnr, 0.0);
}

TEST(AccuracyErrorMetricsTest, SizeMismatchIsAnInfiniteError) {
    EXPECT_TRUE(std::isinf(accuracy::workingError(RefImage::make(2, 1), RefImage::make(1, 2), 3).maxAbs));
    EXPECT_TRUE(std::isinf(accuracy::lsbError8(RefImage::make(2, 1), RefImage::make(1, 2), 3)));
}

TEST(AccuracyErrorMetricsTest, EightBitErrorInLsbsAgainstTheClampedReference) {
    // 128/255 against 0.5 (127.5): half an LSB; out-of-range references clamp as the file stores them.
    const RefImage gpu8 = image2({128.0 / 255.0, 0.0, 1.0, 1.0}, {0.0, 1.0, 130.0 / 255.0, 1.0});
    const RefImage ref = image2({0.5, -0.2, 1.3, 1.0}, {0.0, 7.0, 0.5, 0.0});
    EXPECT_NEAR(accuracy::lsbError8(gpu8, ref, 3), 2.5, 1e-12);   // 130 against 127.5
    EXPECT_NEAR(accuracy::lsbError8(gpu8, ref, 4), 255.0, 1e-12); // alpha 1 against 0
    const RefImage exact = image2({0.5, 0.0, 1.0, 1.0}, {0.0, 1.0, 128.0 / 255.0, 1.0});
    EXPECT_NEAR(accuracy::lsbError8(image2({128.0 / 255.0, 0, 1, 1}, {0, 1, 128.0 / 255.0, 1}), exact, 4),
                0.5, 1e-12);
}

TEST(AccuracyErrorMetricsTest, PsnrFromMse) {
    EXPECT_DOUBLE_EQ(accuracy::psnrFromMse(1e-4), 40.0);
    EXPECT_DOUBLE_EQ(accuracy::psnrFromMse(1.0, 255.0), 20.0 * std::log10(255.0));
    EXPECT_TRUE(std::isinf(accuracy::psnrFromMse(0.0)));
}

} // namespace
