// The per-pixel colour family (BlackAndWhite, Bleach, Brighten, ColorFilter, Clipper, Squisher, Posterize,
// Sepia2, Thermal, CrazyBars, CrazyColors, Tiles) against its float64 references in every TextureFormat,
// parameter sweeps, the fixed bugs of pixellight-behaviour §3.3 shown one by one, and the effect chains on
// 8-bit and float inputs. Tolerances: tests/data/tolerances/pixelcolor.csv over default.csv.
#include "GlHarness.h"
#include "ReferenceCheck.h"
#include "TestSupport.h"

#include <array>
#include <cmath>
#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

using reference::Rgba;

const char* const kTimer = "<Float Name=\"Timer\">1.3</Float>";

struct Material {
    std::string name;
    std::vector<std::string> overrides; // always applied (Timer for the animated ones)
    int width = 37;
    int height = 23;
};

// Tiles are tested at 128x72: with 64 tiles across the width a tile is 2 pixels, so no pixel centre sits on a
// tile border or a tile diagonal, where float32 and float64 could pick different tiles (a 37-pixel width puts
// pixel 18 exactly on a border).
const std::vector<Material>& materials() {
    static const std::vector<Material> m = {
        {"ColorBlackAndWhite", {}},     {"ColorBleach", {}},
        {"ColorBrighten", {}},          {"ColorFilter", {}},
        {"ColorClipper", {}},           {"ColorSquisher", {}},
        {"ColorPosterize", {}},         {"ColorSepia2", {}},
        {"ColorThermal", {}},           {"ColorCrazyBars", {kTimer}},
        {"ColorCrazyColors", {kTimer}}, {"ColorTiles", {}, 128, 72},
    };
    return m;
}

struct Case {
    Material material;
    std::string format;
};

class PixelColorGLTest : public ::testing::TestWithParam<Case> {};

TEST_P(PixelColorGLTest, MatchesFloat64Reference) {
    ReferenceCase rc;
    rc.material = GetParam().material.name;
    rc.format = GetParam().format;
    rc.overrides = GetParam().material.overrides;
    rc.width = GetParam().material.width;
    rc.height = GetParam().material.height;
    EXPECT_EQ(checkAgainstReference(rc).failures, 0);
}

std::vector<Case> allCases() {
    std::vector<Case> out;
    for (const std::string& f : allFormats()) {
        for (const Material& m : materials()) {
            out.push_back({m, f});
        }
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Materials, PixelColorGLTest, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& i) {
                             return i.param.material.name + "_" + i.param.format;
                         });

// --- Parameter sweeps: 3+ values of each material's main parameters, extremes included.
// ---------------------------

std::string el(const std::string& type, const std::string& name, const std::string& value) {
    return "<" + type + " Name=\"" + name + "\">" + value + "</" + type + ">";
}

long sweep(const std::string& material, const std::string& format, std::vector<std::string> overrides,
           int w = 37, int h = 23) {
    ReferenceCase rc;
    rc.material = material;
    rc.format = format;
    rc.overrides = std::move(overrides);
    rc.width = w;
    rc.height = h;
    return checkAgainstReference(rc).failures;
}

TEST(PixelColorSweepGLTest, BlackAndWhiteAcrossThresholdAndWeights) {
    for (const char* mid : {"-1", "0.2", "0.5", "0.9", "3"}) {
        for (const char* lum : {"0.299 0.587 0.184", "0.2125 0.7154 0.0721", "0 0 1"}) {
            for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
                EXPECT_EQ(sweep("ColorBlackAndWhite", f,
                                {el("Float", "MiddleIntensity", mid), el("Float3", "LuminanceConvert", lum),
                                 el("Float", "EffectWeight", "0.8")}),
                          0)
                    << mid << " / " << lum << " / " << f;
            }
        }
    }
}

TEST(PixelColorSweepGLTest, BleachAcrossOpacity) {
    for (const char* o : {"0", "0.4", "1", "2"}) {
        for (const char* f : {"R8G8B8A8", "R32G32B32A32F"}) {
            EXPECT_EQ(sweep("ColorBleach", f, {el("Float", "Opacity", o)}), 0) << o << " " << f;
        }
    }
}

TEST(PixelColorSweepGLTest, BrightenAcrossOpacityAndColour) {
    for (const char* o : {"0", "0.5", "1", "1.5"}) {
        for (const char* b : {"1 1 1", "0.2 0.4 0.9", "3 0 -1"}) {
            for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
                EXPECT_EQ(sweep("ColorBrighten", f,
                                {el("Float", "Opacity", o), el("Float3", "BlendColor", b),
                                 el("Float", "EffectWeight", "0.6")}),
                          0)
                    << o << " / " << b << " / " << f;
            }
        }
    }
}

TEST(PixelColorSweepGLTest, ColorFilterAcrossFilters) {
    for (const char* v : {"1 0.4 0.4 1", "0 0 0 0", "2 -1 0.5 1", "0.3 1 1 0.2"}) {
        for (const char* f : {"R8G8B8A8", "R32G32B32A32F"}) {
            EXPECT_EQ(
                sweep("ColorFilter", f, {el("Float4", "Filter", v), el("Float", "EffectWeight", "0.9")}), 0)
                << v << " " << f;
        }
    }
}

TEST(PixelColorSweepGLTest, ClipperAndSquisherAcrossRanges) {
    const std::vector<std::pair<const char*, const char*>> ranges = {
        {"0.2 0.5 0.3 1", "0.8 0.9 1 1"},   // the defaults
        {"0 0 0 0", "1 1 1 1"},             // identity
        {"0.5 0.5 0.5 1", "0.5 0.5 0.5 1"}, // empty ranges: Squisher's step
        {"0.7 0.1 -1 0", "0.3 0.2 2 1"},    // inverted red range, wide blue one
    };
    for (const auto& [lo, hi] : ranges) {
        for (const char* m : {"ColorClipper", "ColorSquisher"}) {
            for (const char* f : {"R8G8B8", "R16G16B16A16F", "R32G32B32A32F"}) {
                EXPECT_EQ(sweep(m, f, {el("Float4", "MinColor", lo), el("Float4", "MaxColor", hi)}), 0)
                    << m << " " << lo << " .. " << hi << " " << f;
            }
        }
    }
}

TEST(PixelColorSweepGLTest, PosterizeAcrossGammaAndColors) {
    for (const char* g : {"0", "0.45", "1", "2.2"}) {
        for (const char* n : {"0", "2", "8", "100"}) {
            for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
                EXPECT_EQ(sweep("ColorPosterize", f, {el("Float", "Gamma", g), el("Float", "Colors", n)}), 0)
                    << "Gamma " << g << " Colors " << n << " " << f;
            }
        }
    }
}

TEST(PixelColorSweepGLTest, Sepia2AcrossMatrices) {
    const std::vector<std::vector<const char*>> rows = {
        {"0.299 0.587 0.184 0.31", "0.299 0.587 0.184 0.17", "0.299 0.587 0.184 -0.09"}, // defaults
        {"1 0 0 0", "0 1 0 0", "0 0 1 0"},                                               // identity
        {"0.393 0.769 0.189 0", "0.349 0.686 0.168 0", "0.272 0.534 0.131 0"},           // classic sepia
        {"0 0 1 0.1", "-1 2 0 0", "0.5 0.5 0 -0.5"},                                     // mixing, negative
    };
    for (const auto& r : rows) {
        for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
            EXPECT_EQ(sweep("ColorSepia2", f,
                            {el("Float4", "TintColor[0]", r[0]), el("Float4", "TintColor[1]", r[1]),
                             el("Float4", "TintColor[2]", r[2])}),
                      0)
                << r[0] << " / " << f;
        }
    }
}

TEST(PixelColorSweepGLTest, ThermalAcrossWeights) {
    for (const char* lum :
         {"0.299 0.587 0.184", "0.2125 0.7154 0.0721", "1 0 0", "0 0 0", "-0.47 1.03 1.91"}) {
        for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
            EXPECT_EQ(sweep("ColorThermal", f,
                            {el("Float3", "LuminanceConvert", lum), el("Float", "EffectWeight", "0.7")}),
                      0)
                << lum << " " << f;
        }
    }
}

TEST(PixelColorSweepGLTest, CrazyBarsAcrossScaleAndTime) {
    for (const char* s : {"0.002", "0.3", "1", "4"}) {
        for (const char* t : {"0", "1.3", "250"}) {
            for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
                EXPECT_EQ(
                    sweep("ColorCrazyBars", f, {el("Float", "ColorScaleY", s), el("Float", "Timer", t)}), 0)
                    << "ColorScaleY " << s << " Timer " << t << " " << f;
            }
        }
    }
}

TEST(PixelColorSweepGLTest, CrazyColorsAcrossTimeAndOffsets) {
    for (const char* t : {"0", "1.3", "250"}) {
        for (const char* off : {"10 20 30", "0 0 0", "100 3 -40"}) {
            for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
                EXPECT_EQ(sweep("ColorCrazyColors", f,
                                {el("Float", "Timer", t), el("Float3", "ColorOffsetY", off),
                                 el("Float3", "ColorOffsetX", off), el("Float3", "ColorScaleX", "1 2 0.5"),
                                 el("Float3", "ColorSpeedY", "-1 0 4")}),
                          0)
                    << "Timer " << t << " offsets " << off << " " << f;
            }
        }
    }
}

TEST(PixelColorSweepGLTest, TilesAcrossCountAndEdge) {
    // Tile sides of 128, 32, 8, 2 and 1 pixels: exact in float, so the tile choice is well defined (see
    // above).
    for (const char* n : {"1", "4", "16", "64", "128"}) {
        for (const char* e : {"0", "0.15", "0.5"}) {
            for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
                EXPECT_EQ(sweep("ColorTiles", f,
                                {el("Float", "Tiles", n), el("Float", "EdgeWidth", e),
                                 el("Float3", "EdgeColor", "0.7 0.2 1.4")},
                                128, 72),
                          0)
                    << "Tiles " << n << " EdgeWidth " << e << " " << f;
            }
        }
    }
}

// --- The fixed bugs, one by one.
// ---------------------------------------------------------------------------------

// Runs one material on a uniform w x h image of the colour rgba and returns the output (bottom-up RGBA).
reference::RefImage runUniform(const std::string& material, const std::string& format,
                               const std::vector<std::string>& overrides, const std::array<float, 4>& rgba,
                               int w = 8, int h = 4) {
    const bool floatFormat = format.find('F') != std::string::npos;
    const auto dir = scratchDir("pixelcolor-uniform-" + material);
    std::string text = "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General TextureFormat=\"" +
                       format + "\"/>\n  <Pass Material=\"PostProcess/" + material + ".mat\">\n";
    for (const std::string& o : overrides) {
        text += "    " + o + "\n";
    }
    text += "  </Pass>\n</PostProcess>\n";
    const std::string chain = writeFile(dir / "c.pp", text).string();
    image::Image in =
        image::Image::allocate(w, h, 4, floatFormat ? image::PixelType::F32 : image::PixelType::U8,
                               floatFormat ? image::Encoding::Linear : image::Encoding::Srgb);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int k = 0; k < 4; ++k) {
                in.store(x, y, k, rgba[static_cast<std::size_t>(k)]);
            }
        }
    }
    auto run = runChain({chain}, in, {}, 4);
    if (!run) {
        ADD_FAILURE() << "the chain did not run";
        return {};
    }
    return run->ref;
}

TEST(PixelColorBugGLTest, ThermalAtExactlyPointEightIsRed) {
    // Luminance exactly 0.8: with weights (1, 0, 0) it is the red channel itself, 0.8f in float32. The
    // original tested i > 0.8 for red and i < 0.8 for orange, so this pixel got no colour at all.
    for (const char* f : {"R32G32B32A32F"}) {
        const auto out = runUniform("ColorThermal", f, {el("Float3", "LuminanceConvert", "1 0 0")},
                                    {0.8f, 0.3f, 0.9f, 0.6f});
        for (const Rgba& p : out.pixels) {
            EXPECT_EQ(p[0], 1.0) << f;
            EXPECT_EQ(p[1], 0.0) << f;
            EXPECT_EQ(p[2], 0.0) << f;
            EXPECT_NEAR(p[3], 0.6, 1e-3) << f << ": alpha kept";
        }
    }
    // Just below 0.8 is still orange: the band boundary itself moved, nothing else.
    const auto below = runUniform("ColorThermal", "R32G32B32A32F",
                                  {el("Float3", "LuminanceConvert", "1 0 0")}, {0.79999f, 0.0f, 0.0f, 1.0f});
    EXPECT_EQ(below.at(0, 0)[0], 1.0);
    EXPECT_EQ(below.at(0, 0)[1], 0.5);
    // A luminance that overflows to +Inf is red; one that becomes NaN on the way (+Inf - Inf) is red too,
    // where the original left it undefined.
    for (const char* lum : {"2 2 0", "2 -2 0"}) {
        const auto o = runUniform("ColorThermal", "R32G32B32A32F", {el("Float3", "LuminanceConvert", lum)},
                                  {3e38f, 3e38f, 3e38f, 1.0f});
        EXPECT_EQ(o.at(0, 0)[0], 1.0) << lum;
        EXPECT_EQ(o.at(0, 0)[1], 0.0) << lum;
        EXPECT_EQ(o.at(0, 0)[2], 0.0) << lum;
    }
}

TEST(PixelColorBugGLTest, SquisherWithTheDefaultColoursKeepsAFiniteAlpha) {
    // Defaults Min.a = Max.a = 1: the original's alpha was (clamp(a, 1, 1) - 1) / (1 - 1) = 0/0.
    for (const char* f : {"R8G8B8A8", "R16G16B16A16F", "R32G32B32A32F"}) {
        const auto out = runUniform("ColorSquisher", f, {}, {0.5f, 0.7f, 0.65f, 0.4f});
        const Rgba& p = out.at(3, 2);
        EXPECT_TRUE(std::isfinite(p[3])) << f;
        EXPECT_NEAR(p[3], 0.4, 2.0 / 255) << f << ": alpha kept";
        EXPECT_NEAR(p[0], 0.5, 2.0 / 255) << f; // (0.5 - 0.2) / 0.6
        EXPECT_NEAR(p[1], 0.5, 2.0 / 255) << f; // (0.7 - 0.5) / 0.4
        EXPECT_NEAR(p[2], 0.5, 2.0 / 255) << f; // (0.65 - 0.3) / 0.7
    }
}

TEST(PixelColorBugGLTest, SquisherWithAnEmptyRangeIsAStepNotNaN) {
    const std::vector<std::string> o = {el("Float4", "MinColor", "0.5 0.5 0.5 0.5"),
                                        el("Float4", "MaxColor", "0.5 0.5 0.5 0.5")};
    for (const char* f : {"R16G16B16A16F", "R32G32B32A32F"}) {
        const auto out = runUniform("ColorSquisher", f, o, {0.75f, 0.5f, -2.0f, 1.0f});
        const Rgba& p = out.at(0, 0);
        EXPECT_EQ(p[0], 1.0) << f; // above Min
        EXPECT_EQ(p[1], 0.0) << f; // at Min
        EXPECT_EQ(p[2], 0.0) << f; // below Min
    }
}

TEST(PixelColorBugGLTest, Sepia2IsTheMatrixProductOfTheOriginalColour) {
    // A matrix whose rows read different channels, so the original's in-place update (green computed from the
    // new red, blue from the new red and green) would give another result: in place, g' = 0.5 r' + ... .
    const std::vector<std::string> o = {el("Float4", "TintColor[0]", "0 0 1 0.1"),
                                        el("Float4", "TintColor[1]", "0.5 0.25 0 0"),
                                        el("Float4", "TintColor[2]", "0.25 0.25 0.5 -0.05")};
    const double r = 0.2, g = 0.4, b = 0.8;
    const double r1 = b + 0.1;            // 0.9
    const double g1 = 0.5 * r + 0.25 * g; // 0.2  (in place: 0.5 * 0.9 + 0.1 = 0.55)
    const double b1 =
        0.25 * r + 0.25 * g + 0.5 * b - 0.05; // 0.5 (in place: 0.225 + 0.1375 + 0.4 - 0.05 = 0.7125)
    const auto out = runUniform("ColorSepia2", "R32G32B32A32F", o, {0.2f, 0.4f, 0.8f, 0.3f});
    const Rgba& p = out.at(1, 1);
    EXPECT_NEAR(p[0], r1, 1e-6);
    EXPECT_NEAR(p[1], g1, 1e-6);
    EXPECT_NEAR(p[2], b1, 1e-6);
    EXPECT_NEAR(p[3], 0.3, 1e-6);
    // The defaults: every row is the luminance (0.299, 0.587, 0.184) of the original colour plus its offset.
    const auto d = runUniform("ColorSepia2", "R32G32B32A32F", {}, {0.2f, 0.4f, 0.8f, 1.0f});
    const double lum = 0.299 * 0.2 + 0.587 * 0.4 + 0.184 * 0.8;
    EXPECT_NEAR(d.at(0, 0)[0], lum + 0.31, 1e-6);
    EXPECT_NEAR(d.at(0, 0)[1], lum + 0.17, 1e-6);
    EXPECT_NEAR(d.at(0, 0)[2], lum - 0.09, 1e-6);
}

TEST(PixelColorBugGLTest, PosterizeOfNegativeAndHugeFloatsIsFinite) {
    for (const char* g : {"0", "0.45", "2.2", "-3"}) {
        for (const char* n : {"0", "-4", "8"}) {
            const auto out = runUniform("ColorPosterize", "R32G32B32A32F",
                                        {el("Float", "Gamma", g), el("Float", "Colors", n)},
                                        {-0.5f, -3.0f, 60000.0f, 1.0f});
            for (int k = 0; k < 3; ++k) {
                EXPECT_TRUE(std::isfinite(out.at(0, 0)[k]))
                    << "Gamma " << g << " Colors " << n << " channel " << k;
            }
        }
    }
    // Odd symmetry: -0.3 with 8 levels and Gamma 1 is -floor(2.4) / 8 = -2/8, the mirror image of 0.3.
    const auto neg = runUniform("ColorPosterize", "R32G32B32A32F", {}, {-0.3f, 0.3f, 0.0f, 1.0f});
    EXPECT_NEAR(neg.at(0, 0)[0], -0.25, 1e-6);
    EXPECT_NEAR(neg.at(0, 0)[1], 0.25, 1e-6);
    EXPECT_NEAR(neg.at(0, 0)[2], 0.0, 1e-6);
}

TEST(PixelColorBugGLTest, NoMaterialMakesNaNOrInfFromFiniteExtremes) {
    // Every material on large, negative and zero inputs in a float32 chain: nothing may come out NaN or Inf.
    const std::vector<std::array<float, 4>> inputs = {
        {-0.5f, 2.5f, 0.0f, 1.0f}, {60000.0f, -60000.0f, 1e-30f, 0.5f}, {0.0f, 0.0f, 0.0f, 0.0f}};
    for (const Material& m : materials()) {
        for (const auto& rgba : inputs) {
            const auto out = runUniform(m.name, "R32G32B32A32F", m.overrides, rgba);
            for (const Rgba& p : out.pixels) {
                for (int k = 0; k < 4; ++k) {
                    ASSERT_TRUE(std::isfinite(p[k])) << m.name << " on " << rgba[0] << "," << rgba[1] << ","
                                                     << rgba[2] << " channel " << k;
                }
            }
        }
    }
}

TEST(PixelColorBugGLTest, BrightenCapsTheBlendAtWhiteButKeepsHighlights) {
    // Opacity 0.5 towards white: 0.6 -> 0.8; 4.0 -> 2.5 (the original's min(.., 1) gave 1: a highlight
    // flattened); a blend colour above white cannot push a channel above 1 (0.5 -> min(1.25, 1)).
    const auto out = runUniform("ColorBrighten", "R32G32B32A32F", {el("Float3", "BlendColor", "1 1 2")},
                                {0.6f, 4.0f, 0.5f, 1.0f});
    EXPECT_NEAR(out.at(0, 0)[0], 0.8, 1e-6);
    EXPECT_NEAR(out.at(0, 0)[1], 2.5, 1e-6);
    EXPECT_NEAR(out.at(0, 0)[2], 1.0, 1e-6);
}

TEST(PixelColorBugGLTest, TilesAreSquareInPixels) {
    // A 64x16 target, 4 tiles across: 16-pixel squares, so exactly one row of tiles. Each tile is the colour
    // at its centre: on a horizontal ramp, the ramp at x = 8, 24, 40, 56.
    const auto dir = scratchDir("pixelcolor-tiles-square");
    image::Image in = image::Image::allocate(64, 16, 4, image::PixelType::F32, image::Encoding::Linear);
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 64; ++x) {
            for (int k = 0; k < 3; ++k) {
                in.store(x, y, k, static_cast<float>(x) + (k == 1 ? static_cast<float>(y) * 100.0f : 0.0f));
            }
            in.store(x, y, 3, 1.0f);
        }
    }
    const std::string chain =
        writeFile(dir / "t.pp",
                  "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General "
                  "TextureFormat=\"R32G32B32A32F\"/>\n  <Pass Material=\"PostProcess/ColorTiles.mat\">\n"
                  "    <Float Name=\"Tiles\">4</Float>\n    <Float Name=\"EdgeWidth\">0</Float>\n"
                  "  </Pass>\n</PostProcess>\n")
            .string();
    auto run = runChain({chain}, in, {}, 4);
    ASSERT_TRUE(run);
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 64; ++x) {
            const double centreX =
                (x / 16) * 16 + 7.5; // sampling at pixel 8.0 = halfway between texels 7 and 8
            EXPECT_NEAR(run->ref.at(x, y)[0], centreX, 1e-4) << x << "," << y;
            EXPECT_NEAR(run->ref.at(x, y)[1], centreX + 750.0, 1e-2) << x << "," << y; // centre row y = 7.5
        }
    }
}

// --- The effect chains on an 8-bit picture and a float linear picture.
// -------------------------------------------

const std::vector<std::string>& effectNames() {
    static const std::vector<std::string> e = {"BlackAndWhite", "Bleach",    "Brighten",    "ColorFilter",
                                               "Clipper",       "Squisher",  "Posterize",   "Sepia2",
                                               "Thermal",       "CrazyBars", "CrazyColors", "Tiles"};
    return e;
}

TEST(PixelColorChainGLTest, EveryEffectAppliesToAn8BitAndAFloatPicture) {
    for (const std::string& name : effectNames()) {
        const std::string chain = (sourceDir() / "effects" / (name + ".pp")).string();
        image::Image ldr = makePattern(45, 29, 3, image::PixelType::U8);
        auto a = runChain({chain}, ldr, {}, 3);
        ASSERT_TRUE(a) << name;
        EXPECT_EQ(a->output.width, 45) << name;
        EXPECT_EQ(a->output.height, 29) << name;
        EXPECT_TRUE(a->diagnostics.empty()) << name << ": " << a->diagnostics;
        image::Image hdr = makePattern(45, 29, 4, image::PixelType::F32, -0.25, 4.0, 7);
        auto b = runChain({chain}, hdr, {}, 4);
        ASSERT_TRUE(b) << name;
        EXPECT_EQ(b->output.width, 45) << name;
        EXPECT_EQ(b->output.height, 29) << name;
        for (const auto* run : {&*a, &*b}) {
            for (const Rgba& p : run->ref.pixels) {
                for (int k = 0; k < 4; ++k) {
                    ASSERT_TRUE(std::isfinite(p[k])) << name;
                }
            }
        }
    }
}

} // namespace
} // namespace ppfx::test
