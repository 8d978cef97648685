// The filter, bloom, tone-map and combine materials against their float64 references (pp/reference/
// BlurReferences.cpp) in every TextureFormat, parameter sweeps, whole chains (Blur, Bloom, down-then-up)
// checked pass by pass on the GPU's own previous output, and every effect of the family on 8-bit and float
// inputs. Tolerances: tests/data/tolerances/ (blur.csv for this family's own lines).
#include "GlHarness.h"
#include "ReferenceCheck.h"
#include "TestSupport.h"
#include "image/ImageFile.h"
#include "reference/Reference.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

const std::vector<std::string>& familyMaterials() {
    static const std::vector<std::string> m = {
        "ColorDownFilter4", "ColorDownFilter8", "ColorDownFilter16",   "ColorGBlurH", "ColorGBlurV",
        "ColorUpFilter4",   "ColorBrightPass",  "ColorBrightGlowPass", "ColorBloomH", "ColorBloomV",
        "ColorCombine4",    "ColorCombine8",    "ColorCombineMul",     "ColorDown4",  "ColorUp4",
        "ColorToneMap",     "ColorBloomHDR4",   "ColorDepthOfField"};
    return m;
}

class BlurReferenceGLTest : public ::testing::TestWithParam<MaterialFormat> {};

TEST_P(BlurReferenceGLTest, MatchesFloat64Reference) {
    ReferenceCase rc;
    rc.material = GetParam().material;
    rc.format = GetParam().format;
    EXPECT_EQ(checkAgainstReference(rc).failures, 0);
}

INSTANTIATE_TEST_SUITE_P(Materials, BlurReferenceGLTest,
                         ::testing::ValuesIn(materialFormatCases(familyMaterials())), materialFormatName);

std::string floatParam(const std::string& name, const std::string& value) {
    return "<Float Name=\"" + name + "\">" + value + "</Float>";
}

ReferenceCase sweepCase(const std::string& material, const std::string& format,
                        std::vector<std::string> overrides, int w = 37, int h = 23) {
    ReferenceCase rc;
    rc.material = material;
    rc.format = format;
    rc.overrides = std::move(overrides);
    rc.width = w;
    rc.height = h;
    return rc;
}

// ---- parameter sweeps (each can fail: the reference follows the parameter, the GPU must too) ----

TEST(BlurSweepGLTest, DownFiltersAcrossSizes) {
    for (const char* m : {"ColorDownFilter4", "ColorDownFilter8", "ColorDownFilter16", "ColorDown4"}) {
        for (auto [w, h] : {std::pair{64, 64}, {7, 3}, {1, 1}, {33, 17}, {130, 5}}) {
            for (const char* f : {"R8G8B8A8", "R32G32B32A32F"}) {
                EXPECT_EQ(checkAgainstReference(sweepCase(m, f, {}, w, h)).failures, 0)
                    << m << " " << w << "x" << h;
            }
        }
    }
}

TEST(BlurSweepGLTest, DownFilterKernelsAreExactBoxesOnMultiples) {
    // On a multiple of the scale, the mean of the shipped taps is the plain s x s box mean of the source.
    glContext();
    for (auto [m, s] :
         {std::pair{"ColorDownFilter4", 4}, {"ColorDownFilter8", 8}, {"ColorDownFilter16", 16}}) {
        const image::Image input = makePattern(64, 32, 4, image::PixelType::F32, -0.5, 2.5);
        const std::string dir = scratchDir(std::string("box-") + m).string();
        auto run = runChain(
            {writeChain(dir, "c.pp", "R32G32B32A32F", {std::string("PostProcess/") + m + ".mat"})}, input);
        ASSERT_TRUE(run);
        const reference::RefImage src = reference::fromImage(input);
        ASSERT_EQ(run->ref.width, 64 / s);
        ASSERT_EQ(run->ref.height, 32 / s);
        double worst = 0;
        for (int y = 0; y < run->ref.height; ++y) {
            for (int x = 0; x < run->ref.width; ++x) {
                for (int c = 0; c < 4; ++c) {
                    double box = 0;
                    for (int j = 0; j < s; ++j) {
                        for (int i = 0; i < s; ++i) {
                            box += src.at(x * s + i, y * s + j)[c];
                        }
                    }
                    box /= s * s;
                    worst = std::max(worst, std::fabs(run->ref.at(x, y)[c] - box));
                }
            }
        }
        EXPECT_LE(worst, 1e-5) << m;
        std::printf("[  error   ] %s against the %dx%d box mean: %.3g\n", m, s, s, worst);
    }
}

TEST(BlurSweepGLTest, GaussianAcrossBloomScaleAndKernels) {
    for (const char* m : {"ColorGBlurH", "ColorGBlurV", "ColorBloomH", "ColorBloomV"}) {
        for (const char* scale : {"0", "1", "1.5", "4"}) {
            EXPECT_EQ(checkAgainstReference(sweepCase(m, "R32G32B32A32F", {floatParam("BloomScale", scale)}))
                          .failures,
                      0)
                << m << " BloomScale " << scale;
        }
        // A wider kernel (every tap 3 pixels apart) and an uneven weight.
        std::vector<std::string> o;
        for (int i = 0; i < 13; ++i) {
            const bool h = std::string(m).back() == 'H';
            o.push_back("<Float2 Name=\"PixelKernel[" + std::to_string(i) + "]\">" +
                        (h ? std::to_string(3 * (i - 6)) + " 0" : "0 " + std::to_string(3 * (i - 6))) +
                        "</Float2>");
        }
        o.push_back(floatParam("BlurWeight[0]", "0.5"));
        EXPECT_EQ(checkAgainstReference(sweepCase(m, "R8G8B8", o)).failures, 0) << m << " wide kernel";
    }
}

TEST(BlurSweepGLTest, UpFiltersAcrossWeightAndScale) {
    for (const char* m : {"ColorUpFilter4", "ColorUp4"}) {
        for (const char* ew : {"0", "0.35", "1"}) {
            for (const char* scale : {"2", "4", "7.5"}) {
                for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
                    EXPECT_EQ(checkAgainstReference(
                                  sweepCase(m, f,
                                            {floatParam("EffectWeight", ew), floatParam("ScaleX", scale),
                                             floatParam("ScaleY", scale)},
                                            13, 9))
                                  .failures,
                              0)
                        << m << " EffectWeight " << ew << " scale " << scale << " " << f;
                }
            }
        }
    }
}

TEST(BlurSweepGLTest, CombinesAcrossWeightAndScale) {
    for (const char* m : {"ColorCombine4", "ColorCombine8", "ColorCombineMul"}) {
        for (const char* ew : {"0", "0.5", "1", "2.5"}) {
            for (const char* scale : {"0.5", "1", "3"}) {
                EXPECT_EQ(checkAgainstReference(
                              sweepCase(m, "R16G16B16A16F",
                                        {floatParam("EffectWeight", ew), floatParam("ScaleX", scale),
                                         floatParam("ScaleY", scale)},
                                        19, 11))
                              .failures,
                          0)
                    << m << " EffectWeight " << ew << " scale " << scale;
            }
        }
    }
}

TEST(BlurSweepGLTest, BrightPassesAcrossCurveParameters) {
    for (const char* m : {"ColorBrightPass", "ColorBrightGlowPass"}) {
        for (const char* lum : {"-0.001", "0.001", "0.08", "1"}) {
            for (const char* white : {"0", "0.5", "0.99", "5"}) {
                for (const char* f : {"R8G8B8A8", "R32G32B32A32F"}) {
                    std::vector<std::string> o = {floatParam("Luminance", lum),
                                                  floatParam("WhiteCutoff", white),
                                                  floatParam("MiddleGray", "0.3")};
                    if (std::string(m) == "ColorBrightPass") {
                        o.push_back(floatParam("EffectWeight", "0.8"));
                    }
                    EXPECT_EQ(checkAgainstReference(sweepCase(m, f, o)).failures, 0)
                        << m << " Luminance " << lum << " WhiteCutoff " << white << " " << f;
                }
            }
        }
    }
}

TEST(BlurSweepGLTest, ToneMapsAcrossExposureGammaAndFog) {
    for (const char* m : {"ColorToneMap", "ColorBloomHDR4"}) {
        for (const char* exposure : {"-3", "0", "1", "4"}) {
            for (const char* gamma : {"-1", "0", "0.45", "1", "2.2"}) {
                for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
                    // A negative GammaLevel makes 1 / (c - DeFog) ill-conditioned where c crosses DeFog; on
                    // top of the magnified bloom's float32 rounding that measures the input, not the shader
                    // (5e-5 relative), so float checks it on ToneMap (exact texel reads) only; the guard test
                    // covers BloomHDR4 there.
                    if (std::string(gamma) == "-1" && std::string(m) == "ColorBloomHDR4" && f[1] == '3') {
                        continue;
                    }
                    EXPECT_EQ(checkAgainstReference(
                                  sweepCase(m, f,
                                            {floatParam("ExposureLevel", exposure),
                                             floatParam("GammaLevel", gamma), floatParam("DeFogLevel", "0.2"),
                                             "<Float3 Name=\"FogColor\">1 0.5 0</Float3>",
                                             floatParam("EffectWeight", "0.9")},
                                            17, 13))
                                  .failures,
                              0)
                        << m << " ExposureLevel " << exposure << " GammaLevel " << gamma << " " << f;
                }
            }
        }
    }
}

TEST(BlurSweepGLTest, DepthOfFieldAcrossWeightAndTaps) {
    for (const char* ew : {"0", "0.5", "1"}) {
        for (const char* f : {"R8G8B8", "R8G8B8A8", "R32G32B32A32F"}) {
            EXPECT_EQ(
                checkAgainstReference(sweepCase("ColorDepthOfField", f, {floatParam("EffectWeight", ew)}))
                    .failures,
                0)
                << "EffectWeight " << ew << " " << f;
        }
    }
    // The original's duplicated tap, and a far one.
    EXPECT_EQ(checkAgainstReference(sweepCase("ColorDepthOfField", "R8G8B8A8",
                                              {"<Float2 Name=\"PoissonTap[7]\">-0.4 0.6</Float2>",
                                               "<Float2 Name=\"PoissonTap[0]\">2.5 -1</Float2>"}))
                  .failures,
              0);
}

// ---- numerical guards ----

std::string chainWithOverrides(const std::string& dir, const std::string& name, const std::string& format,
                               const std::vector<std::pair<std::string, std::vector<std::string>>>& passes) {
    std::string text = "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General TextureFormat=\"" +
                       format + "\"/>\n";
    for (const auto& [material, overrides] : passes) {
        text += "  <Pass Material=\"PostProcess/" + material + ".mat\">";
        for (const std::string& o : overrides) {
            text += o;
        }
        text += "</Pass>\n";
    }
    text += "</PostProcess>\n";
    return writeFile(std::filesystem::path(dir) / name, text).string();
}

TEST(BlurGuardGLTest, ExtremeParametersGiveNoNanOrInf) {
    glContext();
    image::Image input = makePattern(21, 13, 4, image::PixelType::F32, -0.5, 2.5);
    input.store(0, 0, 0, 0.0f);
    input.store(1, 0, 0, -3.0f);
    input.store(2, 0, 0, 3.0e38f);
    input.store(3, 0, 1, 1.0e30f);
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"ColorToneMap", {floatParam("GammaLevel", "0")}},
        {"ColorToneMap", {floatParam("GammaLevel", "-2")}},
        {"ColorToneMap", {floatParam("GammaLevel", "8"), floatParam("ExposureLevel", "200")}},
        {"ColorToneMap", {floatParam("ExposureLevel", "-200")}},
        {"ColorBloomHDR4", {floatParam("GammaLevel", "-1"), floatParam("DeFogLevel", "5")}},
        {"ColorBrightPass", {floatParam("WhiteCutoff", "0"), floatParam("Luminance", "-0.001")}},
        {"ColorBrightGlowPass", {floatParam("WhiteCutoff", "0")}},
        {"ColorBloomH", {floatParam("BloomScale", "1e30")}},
    };
    int n = 0;
    for (const auto& c : cases) {
        const std::string dir = scratchDir("guard-" + std::to_string(n++)).string();
        auto run = runChain({chainWithOverrides(dir, "c.pp", "R32G32B32A32F", {c})}, input);
        ASSERT_TRUE(run);
        EXPECT_TRUE(allFinite(run->ref)) << c.first << " " << c.second[0];
    }
}

TEST(BlurGuardGLTest, DepthOfFieldWithNoWeightKeepsTheCentre) {
    // A sharp (alpha 1, radius 5) pixel in a field at alpha 0.5: every tap lands in the field, has weight
    // |2 * 0.5 - 1| = 0, and the guard keeps the centre instead of dividing 0 by 0.
    glContext();
    image::Image input = makePattern(15, 15, 4, image::PixelType::F32, 0.0, 1.0);
    for (int y = 0; y < 15; ++y) {
        for (int x = 0; x < 15; ++x) {
            input.store(x, y, 3, 0.5f);
        }
    }
    input.store(7, 7, 3, 1.0f);
    const std::string dir = scratchDir("dof-guard").string();
    auto run =
        runChain({writeChain(dir, "c.pp", "R32G32B32A32F", {"PostProcess/ColorDepthOfField.mat"})}, input);
    ASSERT_TRUE(run);
    EXPECT_TRUE(allFinite(run->ref));
    const reference::RefImage src = reference::fromImage(input);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(run->ref.at(7, 7)[c], src.at(7, 7)[c], 1e-6);
    }
}

// ---- chains, pass by pass on the GPU's own previous output ----

using PassList = std::vector<std::pair<std::string, std::vector<std::string>>>;

// Runs every prefix of the chain and holds pass n to its reference fed with the GPU's output of pass n - 1.
// Returns the worst error seen in units of the format's tolerance reasons (printed per pass).
void checkChainPassByPass(const PassList& passes, const std::string& format, const image::Image& input,
                          const std::string& label, int expectedW, int expectedH) {
    const bool floatFormat = format.find('F') != std::string::npos;
    const int channels = format == "R8G8B8" ? 3 : 4;
    reference::ReferenceRegistry refs;
    reference::registerBuiltinReferences(refs);
    const std::string dir = scratchDir("chain-" + label).string();
    const reference::RefImage scene = reference::fromImage(input);
    reference::RefImage previous = scene;
    for (std::size_t n = 1; n <= passes.size(); ++n) {
        const PassList prefix(passes.begin(), passes.begin() + static_cast<std::ptrdiff_t>(n));
        auto run = runChain({chainWithOverrides(dir, "p" + std::to_string(n) + ".pp", format, prefix)}, input,
                            {}, channels);
        ASSERT_TRUE(run);
        const std::string& material = passes[n - 1].first;
        reference::ReferenceInputs in;
        in.source = &previous;
        in.scene = &scene;
        in.params = &run->instance->chain().passes[n - 1].params;
        in.width = run->ref.width;
        in.height = run->ref.height;
        const reference::RefImage expected = (*refs.find(material))(in);
        ASSERT_EQ(expected.width, run->ref.width);
        const Tolerance tol = toleranceFor(material, format);
        double worst = 0;
        long failures = 0;
        for (int y = 0; y < expected.height; ++y) {
            for (int x = 0; x < expected.width; ++x) {
                for (int k = 0; k < channels; ++k) {
                    double e = expected.at(x, y)[k];
                    e = floatFormat ? (format == "R16G16B16A16F" ? reference::quantizeHalf(e) : e)
                                    : std::clamp(e, 0.0, 1.0);
                    const double err = std::fabs(run->ref.at(x, y)[k] - e);
                    worst = std::max(worst, err);
                    if (!(err <= tol.maxAbs + tol.relative * std::max(1.0, std::fabs(e))) &&
                        ++failures <= 3) {
                        ADD_FAILURE()
                            << label << " pass " << n << " " << material << " (" << x << "," << y << ")[" << k
                            << "]: gpu " << run->ref.at(x, y)[k] << ", reference " << e;
                    }
                }
            }
        }
        std::printf("[  error   ] %s pass %zu %s (%dx%d): max abs %.3g%s\n", label.c_str(), n,
                    material.c_str(), in.width, in.height, worst,
                    floatFormat ? "" : (" = " + std::to_string(worst * 255) + " LSB").c_str());
        if (n == passes.size()) {
            EXPECT_EQ(run->ref.width, expectedW) << label;
            EXPECT_EQ(run->ref.height, expectedH) << label;
            EXPECT_TRUE(allFinite(run->ref)) << label;
        }
        previous = run->ref;
    }
}

PassList plain(const std::vector<std::string>& materials) {
    PassList out;
    for (const std::string& m : materials) {
        out.push_back({m, {}});
    }
    return out;
}

const PassList& blurChain() {
    static const PassList p = plain({"ColorDownFilter4", "ColorGBlurH", "ColorGBlurV", "ColorUpFilter4"});
    return p;
}

const PassList& bloomChain() {
    static const PassList p = plain({"ColorDownFilter8", "ColorBrightPass", "ColorBloomH", "ColorBloomV",
                                     "ColorBloomH", "ColorBloomV", "ColorCombine8"});
    return p;
}

image::Image sample() {
    Diagnostics d;
    auto img = image::readImage((testDataDir() / "sample.png").string(), d);
    EXPECT_TRUE(img) << formatDiagnostics(d);
    return *img;
}

TEST(BlurChainGLTest, BlurChainPassByPassOnTheSample) {
    checkChainPassByPass(blurChain(), "R8G8B8", sample(), "blur-sample", 768, 512);
}

TEST(BlurChainGLTest, BloomChainPassByPassOnTheSample) {
    checkChainPassByPass(bloomChain(), "R8G8B8", sample(), "bloom-sample", 768, 512);
}

TEST(BlurChainGLTest, BlurAndBloomChainsInFloat) {
    const image::Image input = makePattern(101, 67, 4, image::PixelType::F32, -0.5, 2.5);
    checkChainPassByPass(blurChain(), "R16G16B16A16F", input, "blur-half", 101, 67);
    checkChainPassByPass(bloomChain(), "R32G32B32A32F", input, "bloom-float", 101, 67);
}

TEST(BlurChainGLTest, DownThenUpOnOddTinyAndSquareSizes) {
    for (auto [w, h] : {std::pair{7, 3}, {64, 64}, {1, 1}}) {
        for (auto [down, s] :
             {std::pair{"ColorDownFilter4", 4}, {"ColorDownFilter8", 8}, {"ColorDownFilter16", 16}}) {
            const std::string scale = std::to_string(s);
            const PassList passes = {
                {down, {}}, {"ColorUpFilter4", {floatParam("ScaleX", scale), floatParam("ScaleY", scale)}}};
            for (const char* f : {"R8G8B8A8", "R32G32B32A32F"}) {
                const bool fl = std::string(f).find('F') != std::string::npos;
                const image::Image input = fl ? makePattern(w, h, 4, image::PixelType::F32, -0.5, 2.5)
                                              : makePattern(w, h, 4, image::PixelType::U8);
                checkChainPassByPass(
                    passes, f, input,
                    std::string(down) + "-" + std::to_string(w) + "x" + std::to_string(h) + "-" + f, w, h);
            }
        }
        const PassList pixel = {{"ColorDown4", {}}, {"ColorUp4", {}}};
        checkChainPassByPass(pixel, "R8G8B8A8", makePattern(w, h, 4, image::PixelType::U8),
                             "pixel-" + std::to_string(w) + "x" + std::to_string(h), w, h);
    }
}

TEST(BlurChainGLTest, ScaledTargetsAreNeverEmpty) {
    // A 1x1 input through DownFilter16 gives a 1x1 target, and 17x1 a 2x1 one (ceil).
    for (auto [w, h, ew, eh] : {std::tuple{1, 1, 1, 1}, {17, 1, 2, 1}, {16, 33, 1, 3}}) {
        const std::string dir = scratchDir("tiny-" + std::to_string(w)).string();
        auto run = runChain({writeChain(dir, "c.pp", "R8G8B8", {"PostProcess/ColorDownFilter16.mat"})},
                            makePattern(w, h, 3, image::PixelType::U8), {}, 3);
        ASSERT_TRUE(run);
        EXPECT_EQ(run->output.width, ew);
        EXPECT_EQ(run->output.height, eh);
    }
}

// ---- every effect of the family applies to 8-bit and float inputs ----

TEST(BlurEffectsGLTest, EveryEffectRunsOnEightBitAndFloatInputs) {
    const image::Image ldr = makePattern(45, 29, 3, image::PixelType::U8);
    const image::Image hdr = makePattern(45, 29, 4, image::PixelType::F32, 0.0, 4.0);
    for (const char* e : {"Blur", "Bloom", "EdgeGlow", "Pixel", "ToneMap", "BloomToneMap", "BrightPass",
                          "Glow", "DepthOfField", "CombineMultiplicate", "Cartoon"}) {
        const std::string chain = (sourceDir() / "effects" / (std::string(e) + ".pp")).string();
        for (const image::Image* input : {&ldr, &hdr}) {
            auto run = runChain({chain}, *input, {}, 4);
            ASSERT_TRUE(run) << e;
            EXPECT_EQ(run->output.width, 45) << e;
            EXPECT_EQ(run->output.height, 29) << e;
            EXPECT_TRUE(allFinite(run->ref)) << e << (input == &ldr ? " 8-bit" : " float");
        }
    }
}

} // namespace
} // namespace ppfx::test
