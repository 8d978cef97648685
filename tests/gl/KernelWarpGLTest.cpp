// The kernel, warp and texture materials against their float64 references (pp/reference/
// KernelWarpReferences.cpp) in each TextureFormat, parameter sweeps, the fixed bugs (RadialBlur's centre,
// Layer's coordinates, ASCII's black cells), the effect chains on 8-bit and float input, and the project-made
// textures (AsciiGlyphs, LayerSpot). Tolerances: tests/data/tolerances/kernelwarp.csv.
#include "GlHarness.h"
#include "ReferenceCheck.h"
#include "TestSupport.h"
#include "image/ImageFile.h"
#include "reference/Reference.h"

#include <cmath>
#include <set>

namespace ppfx::test {
namespace {

std::string f1(const char* name, const std::string& v) {
    return std::string("<Float Name=\"") + name + "\">" + v + "</Float>";
}
std::string f2(const char* name, const std::string& v) {
    return std::string("<Float2 Name=\"") + name + "\">" + v + "</Float2>";
}
std::string f3(const char* name, const std::string& v) {
    return std::string("<Float3 Name=\"") + name + "\">" + v + "</Float3>";
}
std::string f4(const char* name, const std::string& v) {
    return std::string("<Float4 Name=\"") + name + "\">" + v + "</Float4>";
}

bool downFilter16Available() {
    return std::filesystem::exists(sourceDir() / "materials/PostProcess/ColorDownFilter16.mat");
}

// ------------------------------------------------------------------------------------------------------------
// Every material in every format.

// The defaults where they make a difference on a small test picture: the warp point of Pull and RadialBlur
// (300, 300) lies outside 37x23, so the cases put it inside; Waves needs a Timer; ASCII magnifies 16 times.
ReferenceCase makeCase(const std::string& material, const std::string& format) {
    ReferenceCase rc;
    rc.material = material;
    rc.format = format;
    if (material == "ColorPull") {
        rc.overrides = {f2("WarpPoint", "18.3 10.6"), f1("WarpDimension", "70")};
    } else if (material == "ColorRadialBlur") {
        rc.overrides = {f2("WarpPoint", "25.2 7.9")};
    } else if (material == "ColorWaves") {
        rc.overrides = {f1("Timer", "0.73")};
    } else if (material == "ColorASCIIUp16") {
        rc.width = 9;
        rc.height = 6;
    }
    return rc;
}

const std::vector<std::string>& materials() {
    static const std::vector<std::string> m = {
        "ColorChalk", "ColorDiagonalBlur", "ColorEmbossed", "ColorLaplaceSharpen", "ColorSharpen",
        "ColorPull",  "ColorRadialBlur",   "ColorWaves",    "ColorLayer",          "ColorASCIIUp16"};
    return m;
}

class KernelWarpGLTest : public ::testing::TestWithParam<MaterialFormat> {};

TEST_P(KernelWarpGLTest, MatchesFloat64Reference) {
    EXPECT_EQ(checkAgainstReference(makeCase(GetParam().material, GetParam().format)).failures, 0);
}

INSTANTIATE_TEST_SUITE_P(Materials, KernelWarpGLTest, ::testing::ValuesIn(materialFormatCases(materials())),
                         materialFormatName);

// ------------------------------------------------------------------------------------------------------------
// Sweeps: the references hold away from the defaults, extremes included. Each runs in an 8-bit and a float
// format (the float one sees inputs in [-0.5, 2.5]).

void sweep(const std::string& material, const std::vector<std::vector<std::string>>& overrideSets, int w = 37,
           int h = 23) {
    for (const std::vector<std::string>& o : overrideSets) {
        for (const char* format : {"R8G8B8", "R32G32B32A32F"}) {
            ReferenceCase rc;
            rc.material = material;
            rc.format = format;
            rc.overrides = o;
            rc.width = w;
            rc.height = h;
            std::string label;
            for (const std::string& s : o) {
                label += s + " ";
            }
            EXPECT_EQ(checkAgainstReference(rc).failures, 0) << format << " " << label;
        }
    }
}

TEST(KernelWarpSweepGLTest, ChalkAcrossScalesAndKernels) {
    sweep("ColorChalk", {{f2("ColorScale", "0 0")},
                         {f2("ColorScale", "1 3"), f1("EffectWeight", "0.5")},
                         {f2("ColorScale", "50 -20")},
                         {f2("PixelKernel[0]", "3 0"), f2("PixelKernel[1]", "0 -2")},
                         {f2("PixelKernel[0]", "40 40"), f2("PixelKernel[1]", "-40 0")}});
}

TEST(KernelWarpSweepGLTest, DiagonalBlurAcrossDivisorsAndKernels) {
    sweep("ColorDiagonalBlur", {{f1("ColorScale", "4")},
                                {f1("ColorScale", "1")},
                                {f1("ColorScale", "0")},
                                {f1("ColorScale", "100"), f1("EffectWeight", "0.3")},
                                {f2("PixelKernel[2]", "-6 6")}, // the controller table's value
                                {f2("PixelKernel[0]", "-1 0"), f2("PixelKernel[3]", "30 -30")}});
}

TEST(KernelWarpSweepGLTest, EmbossedAcrossScalesAndStartColor) {
    sweep("ColorEmbossed", {{f2("ColorScale", "0 0")},
                            {f2("ColorScale", "8 8"), f3("StartColor", "0 0.2 1")},
                            {f2("ColorScale", "-3 1"), f1("EffectWeight", "0.6")},
                            {f2("PixelKernel[0]", "2 0"), f2("PixelKernel[1]", "0 5")}});
}

TEST(KernelWarpSweepGLTest, LaplaceSharpenAcrossWeights) {
    sweep("ColorLaplaceSharpen", {{f1("EffectWeight", "0")},
                                  {f1("EffectWeight", "0.5")},
                                  {f1("EffectWeight", "3")},
                                  {f1("Weight[4]", "-4"), f1("Weight[0]", "2")},
                                  {f2("PixelKernel[0]", "0 -4"), f2("PixelKernel[2]", "4 0")}});
}

TEST(KernelWarpSweepGLTest, SharpenAcrossWeights) {
    sweep("ColorSharpen", {{f1("EffectWeight", "0")},
                           {f1("EffectWeight", "0.5")},
                           {f1("EffectWeight", "2")},
                           {f1("Weight[8]", "1"), f1("Weight[0]", "0")},
                           {f2("PixelKernel[0]", "-3 -3"), f2("PixelKernel[5]", "3 3")}});
}

TEST(KernelWarpSweepGLTest, PullAcrossScalesPointsAndReach) {
    sweep("ColorPull", {{f2("WarpPoint", "18.3 10.6"), f1("WarpDimension", "70"), f1("WarpScale", "-1")},
                        {f2("WarpPoint", "18.3 10.6"), f1("WarpDimension", "70"), f1("WarpScale", "0")},
                        {f2("WarpPoint", "18.3 10.6"), f1("WarpDimension", "70"), f1("WarpScale", "3")},
                        {f2("WarpPoint", "0 0"), f1("WarpDimension", "120"), f1("WarpScale", "-20")},
                        {f2("WarpPoint", "10 10"), f1("WarpDimension", "0")},
                        {f2("WarpPoint", "30 5"), f1("WarpDimension", "-50")},
                        {f2("WarpPoint", "300 300")}, // the default: outside, the picture unchanged
                        {f2("WarpPoint", "18 11"), f1("WarpDimension", "90"), f1("EffectWeight", "0.4")}});
}

TEST(KernelWarpSweepGLTest, RadialBlurAcrossZoomAndCentre) {
    sweep("ColorRadialBlur", {{f2("WarpPoint", "0 0")},
                              {f2("WarpPoint", "18 11"), f1("BlurWidth", "0")},
                              {f2("WarpPoint", "18 11"), f1("BlurStart", "0.5"), f1("BlurWidth", "1")},
                              {f2("WarpPoint", "-20 40"), f1("BlurStart", "2"), f1("BlurWidth", "-1")},
                              {f2("WarpPoint", "300 300")},
                              {f2("WarpPoint", "10.5 3.5"), f1("BlurStart", "0"), f1("BlurWidth", "-3"),
                               f1("EffectWeight", "0.7")}});
}

TEST(KernelWarpSweepGLTest, WavesAcrossTimeOffsetAndScale) {
    sweep("ColorWaves", {{f1("Timer", "0")},
                         {f1("Timer", "1.3"), f2("Scale", "0 0")},
                         {f1("Timer", "100"), f2("Offset", "0.05 0.2"), f2("Scale", "10 -6")},
                         {f1("Timer", "2"), f2("Offset", "0 0"), f2("Speed", "0.5 -3")},
                         {f1("Timer", "0.4"), f2("Scale", "40 40"), f1("EffectWeight", "0.5")}});
}

TEST(KernelWarpSweepGLTest, LayerAcrossBlendAndSize) {
    sweep("ColorLayer",
          {{f4("Blend", "1 1 1 0")},
           {f4("Blend", "0.2 0.5 1 0.5")},
           {f4("Blend", "2 2 2 1"), f1("EffectWeight", "0.6")},
           {"<Texture Name=\"LayerMap\" Create=\"LayerSpot\" Size=\"8\" />"},
           {"<Texture Name=\"LayerMap\" Create=\"LayerSpot\" Size=\"1024\" />"}},
          64, 40);
}

TEST(KernelWarpSweepGLTest, ASCIIAcrossWeightAndBrightness) {
    for (const char* ew : {"0", "0.5", "1", "1.5"}) {
        for (const auto& [lo, hi] : {std::pair{0.0, 0.1}, std::pair{0.0, 1.0}, std::pair{0.8, 1.0}}) {
            ReferenceCase rc;
            rc.material = "ColorASCIIUp16";
            rc.format = "R8G8B8A8";
            rc.overrides = {f1("EffectWeight", ew)};
            rc.width = 11;
            rc.height = 5;
            rc.lo = lo;
            rc.hi = hi;
            EXPECT_EQ(checkAgainstReference(rc).failures, 0)
                << "EffectWeight " << ew << " range " << lo << ".." << hi;
        }
    }
}

// ------------------------------------------------------------------------------------------------------------
// The fixed bugs.

std::string oneChain(const std::string& dir, const std::string& format, const std::string& material,
                     const std::vector<std::string>& overrides) {
    std::string text = "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General TextureFormat=\"" +
                       format + "\"/>\n  <Pass Material=\"PostProcess/" + material + ".mat\">\n";
    for (const std::string& o : overrides) {
        text += "    " + o + "\n";
    }
    text += "  </Pass>\n</PostProcess>\n";
    return writeFile(std::filesystem::path(dir) / "c.pp", text).string();
}

image::Image uniformImage(int w, int h, float v, image::PixelType type = image::PixelType::F32) {
    image::Image img = image::Image::allocate(
        w, h, 4, type, image::isFloat(type) ? image::Encoding::Linear : image::Encoding::Srgb);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 3; ++c) {
                img.store(x, y, c, v);
            }
            img.store(x, y, 3, 1.0f);
        }
    }
    return img;
}

// The original mixed pixel positions with a normalized WarpPoint, so it zoomed about the lower-left corner.
// Now the zoom centre is WarpPoint in pixels: the pixel there keeps its value, while the lower-left corner
// (which the original kept) is blurred like any other pixel.
TEST(KernelWarpBugGLTest, RadialBlurZoomsAboutWarpPoint) {
    const image::Image input = makePattern(48, 32, 4, image::PixelType::F32);
    const std::string chain =
        oneChain(scratchDir("radial-centre").string(), "R32G32B32A32F", "ColorRadialBlur",
                 {f2("WarpPoint", "30.5 20.5"), f1("BlurWidth", "-0.5")});
    auto run = runChain({chain}, input);
    ASSERT_TRUE(run);
    const reference::RefImage in = reference::fromImage(input);
    double atPoint = 0;
    double atCorner = 0;
    for (int k = 0; k < 3; ++k) {
        atPoint = std::max(atPoint, std::fabs(run->ref.at(30, 20)[k] - in.at(30, 20)[k]));
        atCorner = std::max(atCorner, std::fabs(run->ref.at(0, 0)[k] - in.at(0, 0)[k]));
    }
    EXPECT_LT(atPoint, 1e-5) << "the pixel at WarpPoint must not move";
    EXPECT_GT(atCorner, 0.02) << "the lower-left corner is no longer the zoom centre";
}

// The original looked the layer map up at pixel coordinates, so every pixel read the same texel: a flat
// colour. Now it is stretched over the screen: bright in the middle, untouched in the corners, smooth
// between.
TEST(KernelWarpBugGLTest, LayerIsStretchedOverTheScreenNotRepeatedPerPixel) {
    const image::Image input = uniformImage(64, 40, 0.2f);
    const std::string chain =
        oneChain(scratchDir("layer-screen").string(), "R32G32B32A32F", "ColorLayer", {});
    auto run = runChain({chain}, input);
    ASSERT_TRUE(run);
    const double centre = run->ref.at(32, 20)[0];
    const double corner = run->ref.at(0, 0)[0];
    EXPECT_GT(centre - corner, 0.4) << "centre " << centre << ", corner " << corner;
    EXPECT_NEAR(corner, 0.2, 1e-6) << "the corners of the layer are transparent";
    double step = 0;
    for (int y = 0; y < 40; ++y) {
        for (int x = 1; x < 64; ++x) {
            step = std::max(step, std::fabs(run->ref.at(x, y)[0] - run->ref.at(x - 1, y)[0]));
        }
    }
    EXPECT_LT(step, 0.1) << "neighbouring pixels differ by " << step
                         << ": the layer must not repeat per pixel";
}

// A layer map given as a file shows upright: its top row at the top of the screen.
TEST(KernelWarpBugGLTest, LayerFileShowsUpright) {
    const std::string dir = scratchDir("layer-upright").string();
    image::Image map = image::Image::allocate(8, 8, 4, image::PixelType::U8, image::Encoding::Srgb);
    for (int y = 0; y < 8; ++y) { // file rows are top-down: the top half red, the bottom half blue
        for (int x = 0; x < 8; ++x) {
            map.store(x, y, 0, y < 4 ? 1.0f : 0.0f);
            map.store(x, y, 1, 0.0f);
            map.store(x, y, 2, y < 4 ? 0.0f : 1.0f);
            map.store(x, y, 3, 1.0f);
        }
    }
    Diagnostics d;
    ASSERT_TRUE(image::writeImageAtomic(map, dir + "/map.png", d)) << formatDiagnostics(d);
    const std::string chain =
        oneChain(dir, "R8G8B8", "ColorLayer",
                 {"<Texture Name=\"LayerMap\" Filter=\"Linear\">" + dir + "/map.png</Texture>"});
    auto run = runChain({chain}, uniformImage(32, 32, 0.5f, image::PixelType::U8), {}, 3);
    ASSERT_TRUE(run);
    // run->ref is bottom-up: row 31 is the top of the picture.
    EXPECT_NEAR(run->ref.at(16, 31)[0], 1.0, 1e-6);
    EXPECT_NEAR(run->ref.at(16, 31)[2], 0.0, 1e-6);
    EXPECT_NEAR(run->ref.at(16, 0)[0], 0.0, 1e-6);
    EXPECT_NEAR(run->ref.at(16, 0)[2], 1.0, 1e-6);
}

// normalize(0) gave NaN for black cells in the original (and 0 * NaN stays NaN even where the glyph is
// empty).
TEST(KernelWarpBugGLTest, ASCIIOfABlackImageIsFiniteAndBlack) {
    for (const char* format : {"R8G8B8", "R32G32B32A32F"}) {
        const bool isFloat = std::string(format).find('F') != std::string::npos;
        const image::Image input =
            uniformImage(5, 3, 0.0f, isFloat ? image::PixelType::F32 : image::PixelType::U8);
        const std::string chain =
            oneChain(scratchDir(std::string("ascii-black-") + format).string(), format, "ColorASCIIUp16", {});
        auto run = runChain({chain}, input, {}, isFloat ? 4 : 3);
        ASSERT_TRUE(run);
        EXPECT_EQ(run->ref.width, 80);
        EXPECT_EQ(run->ref.height, 48);
        EXPECT_TRUE(allFinite(run->ref)) << format;
        double worst = 0;
        for (const reference::Rgba& p : run->ref.pixels) {
            worst = std::max({worst, std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])});
        }
        EXPECT_EQ(worst, 0.0) << format;
    }
    if (!downFilter16Available()) {
        GTEST_SKIP() << "ColorDownFilter16.mat is not there yet: the whole ASCII chain is not checked";
    }
    auto run = runChain({(sourceDir() / "effects/ASCII.pp").string()}, uniformImage(70, 50, 0.0f));
    ASSERT_TRUE(run);
    EXPECT_TRUE(allFinite(run->ref));
    double worst = 0;
    for (const reference::Rgba& p : run->ref.pixels) {
        worst = std::max({worst, std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])});
    }
    EXPECT_EQ(worst, 0.0);
}

// ------------------------------------------------------------------------------------------------------------
// The whole ASCII chain on the sample: the second pass, fed the GPU's own down-filtered cells, within 1 LSB.

TEST(KernelWarpChainGLTest, ASCIIChainMatchesItsFormulaOnTheSample) {
    if (!downFilter16Available()) {
        GTEST_SKIP() << "ColorDownFilter16.mat is not there yet";
    }
    Diagnostics d;
    auto photo = image::readImage((testDataDir() / "sample.png").string(), d);
    ASSERT_TRUE(photo) << formatDiagnostics(d);
    const std::string dir = scratchDir("ascii-sample").string();
    auto cells = runChain({writeChain(dir, "down.pp", "R8G8B8", {"PostProcess/ColorDownFilter16.mat"})},
                          *photo, {}, 3);
    ASSERT_TRUE(cells);
    EXPECT_EQ(cells->ref.width, (photo->width + 15) / 16);
    auto run = runChain({(sourceDir() / "effects/ASCII.pp").string()}, *photo, {}, 3);
    ASSERT_TRUE(run);
    ASSERT_EQ(run->ref.width, photo->width);
    ASSERT_EQ(run->ref.height, photo->height);
    reference::ReferenceRegistry refs;
    reference::registerBuiltinReferences(refs);
    const runtime::LoadedPass& pass = run->instance->chain().passes[1];
    const reference::RefImage scene = reference::fromImage(*photo);
    reference::ReferenceInputs in;
    in.source = &cells->ref;
    in.scene = &scene;
    in.params = &pass.params;
    in.width = photo->width;
    in.height = photo->height;
    const runtime::ParamValue* atlas = pass.params.find("ASCII");
    ASSERT_NE(atlas, nullptr);
    in.textures["ASCII"] = reference::fromImage(
        *registries().textures.find(atlas->texture.generator)->generate(atlas->texture.args, 0, {}, d));
    const reference::RefImage expected = (*refs.find("ColorASCIIUp16"))(in);
    double worst = 0;
    for (int y = 0; y < photo->height; ++y) {
        for (int x = 0; x < photo->width; ++x) {
            for (int k = 0; k < 3; ++k) {
                worst = std::max(
                    worst, std::fabs(run->ref.at(x, y)[k] - std::clamp(expected.at(x, y)[k], 0.0, 1.0)));
            }
        }
    }
    std::printf("[  error   ] ASCII chain on the sample, pass 2: %.3f LSB\n", worst * 255.0);
    EXPECT_LE(worst * 255.0, 1.0 + 1e-4);
}

// ------------------------------------------------------------------------------------------------------------
// Every effect chain applies to an 8-bit and to a float (linear, up to 4) input: finite, input-sized output.

class KernelWarpEffectGLTest : public ::testing::TestWithParam<std::string> {};

TEST_P(KernelWarpEffectGLTest, AppliesTo8BitAndFloatInput) {
    if (GetParam() == "ASCII" && !downFilter16Available()) {
        GTEST_SKIP() << "ColorDownFilter16.mat is not there yet";
    }
    const std::string chain = (sourceDir() / "effects" / (GetParam() + ".pp")).string();
    for (const bool isFloat : {false, true}) {
        const image::Image input = isFloat ? makePattern(70, 50, 4, image::PixelType::F32, 0.0, 4.0)
                                           : makePattern(70, 50, 3, image::PixelType::U8);
        runtime::FrameTime t;
        t.time = 1.7;
        auto run = runChain({chain}, input, t, isFloat ? 4 : 3);
        ASSERT_TRUE(run) << GetParam();
        EXPECT_EQ(run->output.width, 70) << GetParam();
        EXPECT_EQ(run->output.height, 50) << GetParam();
        EXPECT_TRUE(allFinite(run->ref)) << GetParam() << (isFloat ? " float input" : " 8-bit input");
    }
}

INSTANTIATE_TEST_SUITE_P(Effects, KernelWarpEffectGLTest,
                         ::testing::Values("Chalk", "DiagonalBlur", "Embossed", "LaplaceSharpen", "Sharpen",
                                           "Pull", "RadialBlur", "Waves", "Layer", "ASCII"));

// ------------------------------------------------------------------------------------------------------------
// The project-made textures.

std::optional<image::Image> generate(const std::string& name, const std::map<std::string, std::string>& args,
                                     Diagnostics& d, std::uint64_t seed = 0) {
    const runtime::TextureGeneratorInfo* g = registries().textures.find(name);
    if (g == nullptr) {
        ADD_FAILURE() << "no texture generator " << name;
        return std::nullopt;
    }
    return g->generate(args, seed, {}, d);
}

double sliceCoverage(const image::Image& atlas, int j) {
    double sum = 0;
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            sum += atlas.sample(16 * j + x, y, 0);
        }
    }
    return sum / 256.0;
}

TEST(KernelWarpTextureTest, AsciiGlyphsRampRunsFromSpaceToTheDensestGlyph) {
    Diagnostics d;
    auto atlas = generate("AsciiGlyphs", {}, d);
    ASSERT_TRUE(atlas) << formatDiagnostics(d);
    EXPECT_EQ(atlas->width, 4096);
    EXPECT_EQ(atlas->height, 16);
    EXPECT_EQ(sliceCoverage(*atlas, 0), 0.0) << "black cells are spaces";
    std::set<std::vector<float>> distinct;
    double previous = 0;
    for (int j = 0; j < 256; ++j) {
        const double c = sliceCoverage(*atlas, j);
        EXPECT_GE(c, previous) << "slice " << j << " is sparser than slice " << j - 1;
        previous = c;
        std::vector<float> px;
        for (int y = 0; y < 16; ++y) {
            for (int x = 0; x < 16; ++x) {
                px.push_back(atlas->sample(16 * j + x, y, 0));
            }
        }
        distinct.insert(px);
    }
    EXPECT_GT(previous, 0.2) << "the densest glyph"; // DejaVu Sans Mono: about 0.26
    // Scaled to the font's coverage range, the ramp uses many glyphs (the original's font: 70).
    EXPECT_GE(distinct.size(), 40u);
    std::printf("[  info    ] AsciiGlyphs: %zu distinct glyphs, densest coverage %.3f\n", distinct.size(),
                previous);
    // The same texture for every seed (nothing random).
    Diagnostics d2;
    auto again = generate("AsciiGlyphs", {}, d2, 12345);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->pixels, atlas->pixels);
}

TEST(KernelWarpTextureTest, AsciiGlyphsReportsAMissingFontAndBadArguments) {
    Diagnostics d;
    EXPECT_FALSE(generate("AsciiGlyphs", {{"Font", "/nonexistent/NoSuchMono.ttf"}}, d));
    EXPECT_TRUE(d.has("PPM013")) << formatDiagnostics(d);
    Diagnostics d2;
    EXPECT_FALSE(generate("AsciiGlyphs", {{"Size", "32"}}, d2));
    EXPECT_TRUE(d2.has("PPM013"));
    Diagnostics d3;
    const std::string notAFont = writeFile(scratchDir("ascii-badfont") / "font.ttf", "not a font").string();
    EXPECT_FALSE(generate("AsciiGlyphs", {{"Font", notAFont}}, d3));
    EXPECT_TRUE(d3.has("PPM013")) << formatDiagnostics(d3);
}

TEST(KernelWarpTextureTest, LayerSpotIsASoftRoundLight) {
    Diagnostics d;
    auto spot = generate("LayerSpot", {{"Size", "64"}}, d);
    ASSERT_TRUE(spot) << formatDiagnostics(d);
    EXPECT_EQ(spot->width, 64);
    EXPECT_EQ(spot->height, 64);
    EXPECT_NEAR(spot->sample(32, 32, 3), 0.85, 0.01);
    EXPECT_EQ(spot->sample(0, 0, 3), 0.0f);
    EXPECT_EQ(spot->sample(63, 63, 3), 0.0f);
    EXPECT_GT(spot->sample(32, 32, 1), 0.9f);                    // white core
    EXPECT_LT(spot->sample(32, 12, 2), spot->sample(32, 12, 0)); // amber rim
    for (int x = 1; x < 32; ++x) { // alpha rises monotonically towards the centre
        EXPECT_LE(spot->sample(x - 1, 32, 3), spot->sample(x, 32, 3));
    }
    Diagnostics d2;
    auto other = generate("LayerSpot", {{"Size", "64"}}, d2, 99);
    ASSERT_TRUE(other);
    EXPECT_EQ(other->pixels, spot->pixels);
    for (const char* bad : {"3", "5000", "abc", "12px"}) {
        Diagnostics e;
        EXPECT_FALSE(generate("LayerSpot", {{"Size", bad}}, e)) << bad;
        EXPECT_TRUE(e.has("PPM013")) << bad;
    }
    Diagnostics e;
    EXPECT_FALSE(generate("LayerSpot", {{"Radius", "3"}}, e));
    EXPECT_TRUE(e.has("PPM013"));
}

} // namespace
} // namespace ppfx::test
