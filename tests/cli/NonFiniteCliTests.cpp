// `ppfx apply` on an image with NaN and Inf pixels: they are counted and the first one's position reported
// (PPI010), then kept (the default), set to 0, or the image refused (PPI011) as --non-finite says.
#include "CliSupport.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::test;

// 6x4, finite except pixel (4, 1) (NaN in green) and pixel (1, 3) (+Inf in red).
fs::path nanImage(const fs::path& dir) {
    const fs::path p = dir / "nan.exr";
    EXPECT_TRUE(
        writeTestImage(p, 6, 4, 3, image::PixelType::F32, image::Encoding::Linear, [](int x, int y, int c) {
            if (x == 4 && y == 1 && c == 1) {
                return std::numeric_limits<float>::quiet_NaN();
            }
            if (x == 1 && y == 3 && c == 0) {
                return std::numeric_limits<float>::infinity();
            }
            return 0.1f * static_cast<float>(x + y + c);
        }));
    return p;
}

TEST(NonFiniteTest, CountedReportedAndKeptByDefault) {
    const fs::path dir = scratchDir("nonfinite-keep");
    const fs::path in = nanImage(dir);
    const fs::path out = dir / "out.exr";
    const ProcessResult r =
        runPpfx({"apply", effect("ToneMap.pp").string(), "-i", in.string(), "-o", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning[PPI010]: 2 pixel(s) with NaN or Inf, the first at 4,1"), std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::exists(out));
}

TEST(NonFiniteTest, ZeroReplacesThemAndTheOutputIsFinite) {
    const fs::path dir = scratchDir("nonfinite-zero");
    const fs::path in = nanImage(dir);
    const fs::path out = dir / "out.exr";
    const ProcessResult r = runPpfx({"apply", effect("ToneMap.pp").string(), "-i", in.string(), "-o",
                                     out.string(), "--non-finite", "zero"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("set to 0"), std::string::npos) << r.err;
    const auto img = readTestImage(out);
    ASSERT_TRUE(img);
    for (int y = 0; y < img->height; ++y) {
        for (int x = 0; x < img->width; ++x) {
            for (int c = 0; c < 3; ++c) {
                ASSERT_TRUE(std::isfinite(img->sample(x, y, c))) << x << "," << y << "," << c;
            }
        }
    }
    EXPECT_EQ(img->sample(4, 1, 1), 0.0f) << "ToneMap of 0 is 0";
}

TEST(NonFiniteTest, ErrorRefusesTheImageAndWritesNothing) {
    const fs::path dir = scratchDir("nonfinite-error");
    const fs::path in = nanImage(dir);
    const fs::path out = dir / "out.exr";
    expectRejected({"apply", effect("ToneMap.pp").string(), "-i", in.string(), "-o", out.string(),
                    "--non-finite", "error"},
                   "PPI011", {"the first at 4,1"}, out, in);
}

TEST(NonFiniteTest, FiniteImagesSayNothing) {
    const fs::path dir = scratchDir("nonfinite-none");
    const fs::path in = dir / "ok.exr";
    ASSERT_TRUE(writeTestImage(in, 4, 4, 3, image::PixelType::F32, image::Encoding::Linear,
                               [](int x, int, int) { return 0.25f * static_cast<float>(x); }));
    const ProcessResult r = runPpfx({"apply", effect("ToneMap.pp").string(), "-i", in.string(), "-o",
                                     (dir / "o.exr").string(), "--non-finite", "error", "-q"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("PPI01"), std::string::npos) << r.err;
}

} // namespace
