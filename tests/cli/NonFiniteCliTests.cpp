// `ppfx apply` on an image with NaN and Inf pixels: they are counted and the first one's position reported
// (PPI010), then kept (the default), set to 0, or the image refused (PPI011) as --non-finite says.
#include "CliSupport.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <nlohmann/json.hpp>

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

TEST(NonFiniteTest, ExplainCheckFiniteNamesTheFirstPassThatWritesNaN) {
    const fs::path dir = scratchDir("nonfinite-explain");
    // Pass 0 is harmless; pass 1 takes the square root of (red - 0.5), NaN wherever red < 0.5.
    writeFile(dir / "sqrt.frag",
              "#include \"common/postprocess.glsl\"\nuniform sampler2D SourceColor;\n"
              "uniform float Offset;\nvoid main() {\n    vec4 c = texture(SourceColor, vTexCoord);\n"
              "    fragColor = vec4(sqrt(c.r - Offset), c.g, c.b, 1.0);\n}\n");
    writeFile(dir / "sqrt.mat",
              "<?xml version=\"1.0\"?>\n<Material Version=\"1\">\n  <Shader Fragment=\"sqrt.frag\" />\n"
              "  <Float Name=\"Offset\">0.5</Float>\n</Material>\n");
    writeFile(dir / "c.pp",
              "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n"
              "  <General TextureFormat=\"R32G32B32A32F\" />\n"
              "  <Pass Material=\"PostProcess/ColorMonochrome.mat\" />\n  <Pass Material=\"sqrt.mat\" />\n"
              "</PostProcess>\n");
    const fs::path in = dir / "ramp.exr";
    // Red rises from 0 at the left to 1 at the right: the first NaN is at the top-left pixel.
    ASSERT_TRUE(writeTestImage(in, 8, 2, 3, image::PixelType::F32, image::Encoding::Linear,
                               [](int x, int, int) { return static_cast<float>(x) / 7.0f; }));
    const ProcessResult r =
        runPpfx({"explain", (dir / "c.pp").string(), "-i", in.string(), "--check-finite", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.contains("checkFinite")) << r.out;
    EXPECT_EQ(j["checkFinite"]["pass"], 1);
    EXPECT_EQ(j["checkFinite"]["x"], 0);
    EXPECT_EQ(j["checkFinite"]["inputNonFinitePixels"], 0);
    // With the offset at 0 every value is finite, and the text form says so.
    const ProcessResult ok = runPpfx(
        {"explain", (dir / "c.pp").string(), "-i", in.string(), "--check-finite", "--set", "sqrt.Offset=0"});
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_NE(ok.out.find("check-finite: every step's output is finite"), std::string::npos) << ok.out;
}

} // namespace
