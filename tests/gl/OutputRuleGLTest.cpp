// The runtime's output rule on a real GL context (shaders/common/output.glsl): float targets clamp to their
// largest finite value instead of overflowing to Inf, NaN is kept, a shader the epilogue cannot wrap keeps
// its raw output, and 8-bit targets dither with the CPU's pattern, which removes the banding of an 8-bit
// intermediate that a later pass amplifies.
#include "GlHarness.h"
#include "TestSupport.h"
#include "image/Dither.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;

// A material multiplying colour by Gain, pixel for pixel (texelFetch: linear filtering would spread the NaN
// pixel into its neighbours through zero weights); twoOutputs adds a second vec4 output, which the epilogue
// cannot choose between.
std::string writeGain(const fs::path& dir, const std::string& name, double gain, bool twoOutputs = false) {
    const std::string frag = name + ".frag";
    writeFile(dir / frag, std::string(twoOutputs ? "layout(location = 0) out vec4 fragColor;\n"
                                                   "layout(location = 1) out vec4 spare;\n"
                                                 : "out vec4 fragColor;\n") +
                              "uniform sampler2D SourceColor;\n"
                              "uniform float Gain;\n"
                              "void main() {\n"
                              "    vec4 c = texelFetch(SourceColor, ivec2(gl_FragCoord.xy), 0);\n"
                              "    fragColor = vec4(c.rgb * Gain, c.a);\n" +
                              std::string(twoOutputs ? "    spare = fragColor;\n" : "") + "}\n");
    char g[64];
    std::snprintf(g, sizeof g, "%.9g", gain);
    writeFile(dir / (name + ".mat"), std::string("<Material Version=\"1\"><Shader Fragment=\"") + frag +
                                         "\"/><Float Name=\"Gain\">" + g + "</Float></Material>\n");
    return (dir / (name + ".mat")).string();
}

// 4x1 float input: 1, -1, 1e-3 and a NaN in green.
image::Image clampInput(float scale) {
    image::Image in = image::Image::allocate(4, 1, 4, image::PixelType::F32, image::Encoding::Linear);
    const float v[4] = {1.0f, -1.0f, 1e-3f, 0.5f};
    for (int x = 0; x < 4; ++x) {
        for (int c = 0; c < 3; ++c) {
            in.store(x, 0, c, v[x] * scale);
        }
        in.store(x, 0, 3, 1.0f);
    }
    in.store(3, 0, 1, std::numeric_limits<float>::quiet_NaN());
    return in;
}

TEST(OutputRuleGLTest, HalfTargetsClampToPlusMinus65504AndKeepNaN) {
    const fs::path dir = scratchDir("output-rule-half");
    const std::string chain =
        writeChain(dir.string(), "gain.pp", "R16G16B16A16F", {writeGain(dir, "Gain", 1e6)});
    auto run = runChain({chain}, clampInput(1.0f));
    ASSERT_TRUE(run);
    ASSERT_EQ(run->reports.size(), 1u);
    EXPECT_TRUE(run->reports[0].outputRule);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(run->ref.at(0, 0)[c], 65504.0) << "channel " << c; // 1e6 would be +Inf in half
        EXPECT_EQ(run->ref.at(1, 0)[c], -65504.0) << "channel " << c;
        EXPECT_EQ(run->ref.at(2, 0)[c], 1000.0) << "channel " << c; // in range: untouched
    }
    EXPECT_TRUE(std::isnan(run->ref.at(3, 0)[1])); // reported by explain --check-finite, not hidden
    EXPECT_EQ(run->ref.at(3, 0)[0], 65504.0);
}

TEST(OutputRuleGLTest, FloatTargetsClampToFltMax) {
    const fs::path dir = scratchDir("output-rule-float");
    const std::string chain =
        writeChain(dir.string(), "gain.pp", "R32G32B32A32F", {writeGain(dir, "Gain", 1e38)});
    auto run = runChain({chain}, clampInput(10.0f));
    ASSERT_TRUE(run);
    const double fltMax = std::numeric_limits<float>::max();
    EXPECT_EQ(run->ref.at(0, 0)[0], fltMax); // 1e39 overflows float32
    EXPECT_EQ(run->ref.at(1, 0)[2], -fltMax);
    EXPECT_NEAR(run->ref.at(2, 0)[1], 1e36, 1e30);
    for (int x = 0; x < 3; ++x) {
        for (int c = 0; c < 4; ++c) {
            EXPECT_TRUE(std::isfinite(run->ref.at(x, 0)[c])) << x << " " << c;
        }
    }
}

TEST(OutputRuleGLTest, AShaderWithTwoOutputsIsNotWrappedAndOverflows) {
    // The control case: without the rule the same float32 computation stores Inf, so the clamp above is the
    // rule's. (A half target is no control here: llvmpipe's own float-to-half conversion saturates at 65504,
    // where other GPUs store Inf.)
    const fs::path dir = scratchDir("output-rule-unwrapped");
    const std::string chain =
        writeChain(dir.string(), "gain.pp", "R32G32B32A32F", {writeGain(dir, "Gain2", 1e38, true)});
    auto run = runChain({chain}, clampInput(10.0f));
    ASSERT_TRUE(run);
    ASSERT_EQ(run->reports.size(), 1u);
    EXPECT_FALSE(run->reports[0].outputRule);
    EXPECT_EQ(run->ref.at(0, 0)[0], std::numeric_limits<double>::infinity());
    EXPECT_EQ(run->ref.at(1, 0)[0], -std::numeric_limits<double>::infinity());
    EXPECT_NEAR(run->ref.at(2, 0)[0], 1e36, 1e30);
}

// A constant 8-bit value with a fractional part: 100.3 steps.
std::string writeLevel(const fs::path& dir) {
    writeFile(dir / "level.frag", "out vec4 fragColor;\n"
                                  "uniform float Level;\n"
                                  "void main() { fragColor = vec4(vec3(Level), 1.0); }\n");
    writeFile(dir / "Level.mat", "<Material Version=\"1\"><Shader Fragment=\"level.frag\"/>"
                                 "<Float Name=\"Level\">0.39333333333</Float></Material>\n");
    return (dir / "Level.mat").string();
}

int passStep(const plan::ChainPlan& p, int pass) {
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
        if (p.steps[i].kind == plan::StepKind::Pass && p.steps[i].pass == pass) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

TEST(OutputRuleGLTest, EightBitTargetsDitherWithTheCpuPattern) {
    const fs::path dir = scratchDir("output-rule-dither");
    const std::string chain = writeChain(dir.string(), "level.pp", "R8G8B8A8", {writeLevel(dir)});
    const int w = 128;
    const int h = 64;
    const image::Image in = makePattern(w, h, 4, image::PixelType::U8);
    const float level = 0.39333333333f; // 100.3 / 255

    auto plain = runChain({chain}, in, {}, 4, false);
    ASSERT_TRUE(plain);
    for (const reference::Rgba& p : plain->ref.pixels) {
        ASSERT_EQ(std::lround(p[0] * 255.0), 100); // rounding alone: one flat band
    }

    auto dithered = runChain({chain}, in, {}, 4, true);
    ASSERT_TRUE(dithered);
    const int step = passStep(dithered->plan, 0);
    ASSERT_GE(step, 0);
    long mismatches = 0;
    double sum = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const long got = std::lround(dithered->ref.at(x, y)[0] * 255.0);
            ASSERT_TRUE(got == 100 || got == 101) << x << "," << y << ": " << got; // within one step
            const float offset = image::ditherOffset(x, y, static_cast<std::uint32_t>(step)) *
                                 static_cast<float>(plan::kDitherAmplitude);
            const long expected = std::lround((level + offset / 255.0f) * 255.0f);
            mismatches += got != expected ? 1 : 0;
            sum += static_cast<double>(got);
        }
    }
    // The same pattern as image::ditherOffset (ties at a rounding boundary may go either way).
    EXPECT_LE(mismatches, w * h / 200) << mismatches << " of " << w * h;
    // P(101) = P(0.96 u >= 0.2) for u uniform in [-0.5, 0.5): 0.2917, so the mean is 100.2917 (not 100.3: the
    // amplitude below one step leaves a dead zone of 0.04 steps around each integer).
    EXPECT_NEAR(sum / (w * h), 100.0 + (0.48 - 0.2) / 0.96, 0.02);
}

TEST(OutputRuleGLTest, DitherRemovesTheBandingOfAnAmplifiedEightBitIntermediate) {
    // An 8-bit ramp darkened 16 times into an 8-bit target, then brightened 16 times: without dither the
    // intermediate keeps 16 levels and the output shows bands 16 columns wide; with dither the average of
    // each column follows the ramp.
    const fs::path dir = scratchDir("output-rule-banding");
    const std::string chain =
        writeChain(dir.string(), "band.pp", "R8G8B8A8",
                   {writeGain(dir, "Dark", 1.0 / 16.0), writeGain(dir, "Bright", 16.0)});
    const int w = 240;
    const int h = 96;
    image::Image in = image::Image::allocate(w, h, 4, image::PixelType::U8, image::Encoding::Srgb);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 3; ++c) {
                in.store(x, y, c, static_cast<float>(x) / 255.0f);
            }
            in.store(x, y, 3, 1.0f);
        }
    }
    auto columnRmsError = [&](bool dither) {
        auto run = runChain({chain}, in, {}, 4, dither);
        EXPECT_TRUE(run);
        if (!run) {
            return 1e9;
        }
        double sq = 0;
        for (int x = 0; x < w; ++x) {
            double mean = 0;
            for (int y = 0; y < h; ++y) {
                mean += run->ref.at(x, y)[1] * 255.0;
            }
            mean /= h;
            sq += (mean - x) * (mean - x);
        }
        return std::sqrt(sq / w);
    };
    const double banded = columnRmsError(false);
    const double smooth = columnRmsError(true);
    std::printf("[  error   ] column-mean RMS error, 8-bit intermediate x16: %.3f LSB plain, %.3f dithered\n",
                banded, smooth);
    EXPECT_GT(banded, 4.0); // steps of 16: RMS 16 / sqrt(12) = 4.6
    EXPECT_LT(smooth, 0.25 * banded);
}

} // namespace
} // namespace ppfx::test
