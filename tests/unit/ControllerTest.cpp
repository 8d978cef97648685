// The special classes of the original's controller table: attributes, static pushes (scales, same-name
// values, the EffectWeight rule), --set on attributes, timers, and their diagnostics. No GPU: controllers are
// load-time data plus per-frame updates called directly here.
#include "DiagnosticMatchers.h"
#include "TestSupport.h"
#include "classes/Builtins.h"
#include "plan/ChainPlan.h"
#include "runtime/ChainLoader.h"

#include <cmath>
#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;

class ControllerTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir =
            scratchDir(std::string("ctl-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        effects::registerBuiltins(reg);
        writeFile(dir / "s.frag", "void main() {}\n");
        // A bloom-like chain of 7 passes: down, bright, 4 blurs, combine.
        mat("Down", "<Float Name=\"ScaleX\">0.125</Float><Float Name=\"ScaleY\">0.125</Float>"
                    "<Float Name=\"EffectWeight\">1</Float>");
        mat("Bright", "<Float Name=\"Luminance\">0.5</Float><Float Name=\"MiddleGray\">0.5</Float>"
                      "<Float Name=\"WhiteCutoff\">0.5</Float><Float Name=\"EffectWeight\">1</Float>");
        mat("Blur", "<Float Name=\"BloomScale\">1.5</Float>");
        mat("Up", "<Float Name=\"ScaleX\">8</Float><Float Name=\"ScaleY\">8</Float><Float "
                  "Name=\"EffectWeight\">1</Float>");
        mat("Timed", "<Float Name=\"Timer\">0</Float><Float3 Name=\"ColorOffsetY\">0 0 0</Float3>"
                     "<Float3 Name=\"ColorOffsetX\">0 0 0</Float3><Float Name=\"ScratchPos\">0</Float>");
    }
    void mat(const std::string& name, const std::string& params) {
        writeFile(dir / (name + ".mat"),
                  "<Material Version=\"1\"><Shader Fragment=\"s.frag\"/>" + params + "</Material>\n");
    }
    std::string bloomChain(const std::string& classAttr, const std::string& controller) {
        return writeFile(dir / "bloom.pp",
                         "<PostProcess Version=\"1\">\n" + controller + "  <Pass " + classAttr +
                             "Material=\"Down.mat\"/>\n  <Pass Material=\"Bright.mat\"/>\n"
                             "  <Pass Material=\"Blur.mat\"/>\n  <Pass Material=\"Blur.mat\"/>\n"
                             "  <Pass Material=\"Blur.mat\"/>\n  <Pass Material=\"Blur.mat\"/>\n"
                             "  <Pass Material=\"Up.mat\"/>\n</PostProcess>\n")
            .string();
    }
    std::optional<runtime::LoadedChain> load(const std::string& chain,
                                             std::vector<runtime::ParamOverride> o = {}) {
        return runtime::loadChains({chain}, format::SearchPaths::forDataDir(sourceDir().string()), reg, o,
                                   diags);
    }
    static double v(const runtime::LoadedChain& c, std::size_t pass, const std::string& name,
                    std::size_t k = 0) {
        const runtime::ParamValue* p = c.passes[pass].params.find(name);
        return p == nullptr ? -999.0 : p->values[k];
    }

    fs::path dir;
    runtime::Registries reg;
    Diagnostics diags;
};

TEST_F(ControllerTest, EveryClassOfTheOriginalsTableIsRegisteredWithEffectWeight) {
    for (const char* n : {"ASCII",        "BlackAndWhite", "Bleach",         "Bloom",
                          "BloomToneMap", "Blur",          "BrightPass",     "Brighten",
                          "Chalk",        "Clipper",       "ColorFilter",    "CombineMultiplicate",
                          "CrazyBars",    "CrazyColors",   "DiagonalBlur",   "EdgeDetect",
                          "Embossed",     "Inverse",       "LaplaceSharpen", "Sharpen",
                          "Layer",        "Monochrome",    "OldFilm",        "Pixel",
                          "Posterize",    "Pull",          "RadialBlur",     "Sepia",
                          "Sepia2",       "Squisher",      "Thermal",        "Tiles",
                          "ToneMap",      "Waves",         "Glow",           "DepthOfField"}) {
        const runtime::PassClassInfo* info = reg.classes.find(std::string("PostProcess") + n);
        ASSERT_NE(info, nullptr) << n;
        bool weight = false;
        for (const runtime::AttributeDef& a : info->attributes) {
            weight = weight || (a.name == "EffectWeight" && a.defaults == std::vector<double>{1.0});
        }
        EXPECT_TRUE(weight) << n;
    }
}

TEST_F(ControllerTest, BloomPushesStrengthIntoTheScalesAndItsValuesIntoEveryPassHoldingThem) {
    auto c = load(bloomChain("Class=\"PostProcessBloom\" ", ""));
    ASSERT_TRUE(c) << formatDiagnostics(diags);
    EXPECT_DOUBLE_EQ(v(*c, 0, "ScaleX"), 1.0 / 8);
    EXPECT_DOUBLE_EQ(v(*c, 6, "ScaleY"), 8.0);
    EXPECT_DOUBLE_EQ(v(*c, 1, "WhiteCutoff"), 0.99); // the controller's default, not the material's 0.5
    EXPECT_DOUBLE_EQ(v(*c, 2, "BloomScale"), 1.2);
    EXPECT_DOUBLE_EQ(v(*c, 5, "BloomScale"), 1.2);
    EXPECT_EQ(c->passes[2].params.find("WhiteCutoff"), nullptr); // "all" reaches only passes that hold it
    // The EffectWeight rule: 1 on every pass but the last, which gets the controller's weight (1 by default).
    EXPECT_DOUBLE_EQ(v(*c, 0, "EffectWeight"), 1.0);
    EXPECT_DOUBLE_EQ(v(*c, 6, "EffectWeight"), 1.0);
}

TEST_F(ControllerTest, ControllerElementAttributesAndTheEffectWeightRule) {
    auto c = load(bloomChain("", "  <Controller Class=\"PostProcessBloom\">\n"
                                 "    <Float2 Name=\"Strength\">4 2</Float2>\n"
                                 "    <Float Name=\"EffectWeight\">0.3</Float>\n"
                                 "  </Controller>\n"));
    ASSERT_TRUE(c) << formatDiagnostics(diags);
    EXPECT_DOUBLE_EQ(v(*c, 0, "ScaleX"), 0.25);
    EXPECT_DOUBLE_EQ(v(*c, 0, "ScaleY"), 0.5);
    EXPECT_DOUBLE_EQ(v(*c, 6, "ScaleX"), 4.0);
    EXPECT_DOUBLE_EQ(v(*c, 0, "EffectWeight"), 1.0);
    EXPECT_DOUBLE_EQ(v(*c, 1, "EffectWeight"), 1.0);
    EXPECT_DOUBLE_EQ(v(*c, 6, "EffectWeight"), 0.3);
    // The planner sees the derived scales: 64x32 -> 16x16 -> back to 64x32.
    plan::PlanOptions po;
    auto p = plan::planChain(*c, 64, 32, image::Encoding::Srgb, po, diags);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->steps[0].width, 16);
    EXPECT_EQ(p->steps[0].height, 16);
    EXPECT_EQ(p->outputWidth, 64);
    EXPECT_EQ(p->outputHeight, 32);
}

TEST_F(ControllerTest, SetOnAttributesAndSetOnPassesWhichWins) {
    auto c =
        load(bloomChain("Class=\"PostProcessBloom\" ", ""), {{"PostProcessBloom", "Strength", "2 2"},
                                                             {"1", "WhiteCutoff", "0.7"},
                                                             {"PostProcessBloom", "WhiteCutoff", "0.6"}});
    ASSERT_TRUE(c) << formatDiagnostics(diags);
    EXPECT_DOUBLE_EQ(v(*c, 0, "ScaleX"), 0.5);
    EXPECT_DOUBLE_EQ(v(*c, 1, "WhiteCutoff"), 0.7); // a pass's own --set wins over the controller's push
    Diagnostics d2;
    diags = d2;
    auto bad = load(bloomChain("Class=\"PostProcessBloom\" ", ""), {{"PostProcessBloom", "Strenght", "2 2"}});
    EXPECT_FALSE(bad);
    EXPECT_TRUE(diags.has("PPR007")) << formatDiagnostics(diags);
}

TEST_F(ControllerTest, NonPositiveStrengthIsRefused) {
    auto c = load(bloomChain(
        "",
        "  <Controller Class=\"PostProcessBloom\"><Float2 Name=\"Strength\">0 4</Float2></Controller>\n"));
    EXPECT_FALSE(c);
    EXPECT_TRUE(hasDiagAt(diags, "PPM016", Severity::Error, (dir / "bloom.pp").string(), 2, 3))
        << formatDiagnostics(diags);
}

TEST_F(ControllerTest, ControllerDiagnostics) {
    const std::string path = writeFile(dir / "bad.pp", "<PostProcess Version=\"1\">\n"
                                                       "  <Controller/>\n"
                                                       "  <Controller Class=\"PostProcessNope\"/>\n"
                                                       "  <Controller Class=\"PostProcessBloom\">\n"
                                                       "    <Float Name=\"Colour\">1</Float>\n"
                                                       "    <Float Name=\"Strength\">8</Float>\n"
                                                       "  </Controller>\n"
                                                       "  <Pass Material=\"Down.mat\"/>\n"
                                                       "</PostProcess>\n")
                                 .string();
    auto c = load(path);
    EXPECT_FALSE(c);
    EXPECT_TRUE(hasDiagAt(diags, "PPC019", Severity::Error, path, 2, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPC011", Severity::Error, path, 3, 15));
    EXPECT_TRUE(hasDiagAt(diags, "PPC020", Severity::Error, path, 5, 5)); // unknown attribute
    EXPECT_TRUE(hasDiagAt(diags, "PPC020", Severity::Error, path, 6, 5)); // Float given for a Float2
}

TEST_F(ControllerTest, TimersFollowTheClockAndCrazyColorsGetsItsOffsetY) {
    const std::string path = writeFile(dir / "t.pp", "<PostProcess Version=\"1\">\n"
                                                     "  <Controller Class=\"PostProcessCrazyColors\"/>\n"
                                                     "  <Pass Material=\"Timed.mat\"/>\n</PostProcess>\n")
                                 .string();
    auto c = load(path);
    ASSERT_TRUE(c) << formatDiagnostics(diags);
    // [BUG] fixed: ColorOffsetY reaches the pass (the original wrote it into ColorOffsetX).
    EXPECT_DOUBLE_EQ(v(*c, 0, "ColorOffsetY", 2), 30.0);
    EXPECT_DOUBLE_EQ(v(*c, 0, "ColorOffsetX", 1), 20.0);
    const runtime::PassClassInfo* crazy = reg.classes.find("PostProcessCrazyColors");
    ASSERT_TRUE(crazy->create);
    auto ctl = crazy->create();
    runtime::FrameTime t;
    t.time = 7.5;
    ctl->update(t, c->controllers[0].attributes, c->scopeOf(c->controllers[0]));
    EXPECT_DOUBLE_EQ(v(*c, 0, "Timer"), 7.5);
    auto bars = reg.classes.find("PostProcessCrazyBars")->create();
    bars->update(t, c->controllers[0].attributes, c->scopeOf(c->controllers[0]));
    EXPECT_NEAR(v(*c, 0, "Timer"), 7.5 - 2 * 3.14159265358979323846, 1e-12); // wrapped at 2 pi
}

TEST_F(ControllerTest, OldFilmKeepsTheOriginalsFrozenTimerOnlyWhenAskedTo) {
    for (int original : {0, 1}) {
        const std::string path =
            writeFile(dir / "o.pp", "<PostProcess Version=\"1\">\n  <Controller Class=\"PostProcessOldFilm\">"
                                    "<Integer Name=\"OriginalTimer\">" +
                                        std::to_string(original) +
                                        "</Integer></Controller>\n"
                                        "  <Pass Material=\"Timed.mat\"/>\n</PostProcess>\n")
                .string();
        auto c = load(path);
        ASSERT_TRUE(c) << formatDiagnostics(diags);
        auto ctl = reg.classes.find("PostProcessOldFilm")->create();
        runtime::FrameTime t;
        t.time = 3.0;
        ctl->update(t, c->controllers[0].attributes, c->scopeOf(c->controllers[0]));
        EXPECT_DOUBLE_EQ(v(*c, 0, "Timer"), original ? 0.0 : 3.0);
        EXPECT_DOUBLE_EQ(v(*c, 0, "ScratchPos"), 0.5); // frac(3 / 2) either way
    }
}

} // namespace
} // namespace ppfx::test
