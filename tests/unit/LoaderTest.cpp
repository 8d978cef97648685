// The load stage: chains with their materials, per-pass parameter blocks, inline .pp overrides (PPC017),
// --set overrides (parseOverride, PPR007) and texture generators (PPM013), without a GPU.
#include "DiagnosticMatchers.h"
#include "TestSupport.h"
#include "base/Diagnostic.h"
#include "classes/Builtins.h"
#include "runtime/ChainLoader.h"
#include "runtime/Registries.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <optional>
#include <string>
#include <vector>

namespace {

using ppfx::test::countCode;
using ppfx::test::hasDiagAt;

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::runtime;

double value(const LoadedPass& p, const std::string& name) {
    const ParamValue* v = p.params.find(name);
    return v == nullptr || v->values.empty() ? -12345.0 : v->values[0];
}

class LoaderTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = test::scratchDir(std::string("loader-") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        effects::registerBuiltins(registries);
        test::writeFile(dir / "s.frag", "void main() {}\n");
        aMat = test::writeFile(dir / "Tint.mat", "<Material Version=\"1\">\n"
                                                 "  <Shader Fragment=\"s.frag\"/>\n"
                                                 "  <Float Name=\"Amount\">0.5</Float>\n"
                                                 "  <Float3 Name=\"Colour\">1 0.5 0</Float3>\n"
                                                 "  <Integer Name=\"Taps\">3</Integer>\n"
                                                 "  <Float Name=\"ScaleX\">1</Float>\n"
                                                 "  <Texture Name=\"Noise\" Create=\"OldFilmBlips\"/>\n"
                                                 "</Material>\n")
                   .lexically_normal()
                   .string();
        test::writeFile(dir / "Plain.mat", "<Material Version=\"1\">\n"
                                           "  <Shader Fragment=\"s.frag\"/>\n"
                                           "  <Float Name=\"EffectWeight\">1</Float>\n"
                                           "</Material>\n");
    }

    std::optional<LoadedChain> load(const std::string& chainText,
                                    const std::vector<ParamOverride>& overrides = {}) {
        chainPath = test::writeFile(dir / "c.pp", chainText).string();
        return loadChains({chainPath}, paths, registries, overrides, diags);
    }

    // Passes: 0 Tint, 1 Tint, 2 Plain.
    std::optional<LoadedChain> loadThree(const std::vector<ParamOverride>& overrides = {}) {
        return load("<PostProcess Version=\"1\">\n"
                    "  <Pass Material=\"Tint.mat\"/>\n"
                    "  <Pass Material=\"Tint.mat\"/>\n"
                    "  <Pass Material=\"Plain.mat\"/>\n"
                    "</PostProcess>\n",
                    overrides);
    }

    fs::path dir;
    std::string aMat;
    std::string chainPath;
    format::SearchPaths paths;
    Registries registries;
    Diagnostics diags;
};

TEST(ParseOverrideTest, SplitsTargetParamAndValue) {
    ParamOverride o;
    std::string problem;
    ASSERT_TRUE(parseOverride("Tint.Amount=0.25", o, problem)) << problem;
    EXPECT_EQ(o.target, "Tint");
    EXPECT_EQ(o.param, "Amount");
    EXPECT_EQ(o.value, "0.25");
    ASSERT_TRUE(parseOverride("2.PixelKernel[1]=1.5, -2.5", o, problem)) << problem;
    EXPECT_EQ(o.target, "2");
    EXPECT_EQ(o.param, "PixelKernel[1]");
    EXPECT_EQ(o.value, "1.5, -2.5");
    ASSERT_TRUE(parseOverride("Tint.Amount=", o, problem)); // empty value: rejected later, by type
    EXPECT_EQ(o.value, "");
    for (const char* bad : {"Amount=1", ".Amount=1", "Tint.=1", "Tint.Amount", "Amount=0.5", ""}) {
        problem.clear();
        EXPECT_FALSE(parseOverride(bad, o, problem)) << bad;
        EXPECT_NE(problem.find("MATERIAL.PARAM=VALUE"), std::string::npos) << bad << ": " << problem;
    }
}

TEST_F(LoaderTest, LoadsPassesWithSharedMaterialsAndOwnParameters) {
    std::optional<LoadedChain> c = loadThree();
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
    ASSERT_EQ(c->chains.size(), 1u);
    ASSERT_EQ(c->passes.size(), 3u);
    EXPECT_EQ(c->passes[0].name(), "Tint");
    EXPECT_EQ(c->passes[2].name(), "Plain");
    EXPECT_EQ(c->passes[0].chainPath, chainPath);
    EXPECT_EQ(c->passes[0].material, c->passes[1].material); // parsed once, shared and immutable
    EXPECT_EQ(c->passes[0].material->path, aMat);
    EXPECT_EQ(value(c->passes[0], "Amount"), 0.5);

    // Changing one pass's block leaves the other pass and the material untouched.
    c->passes[0].params.setFloats("Amount", {0.9});
    EXPECT_EQ(value(c->passes[0], "Amount"), 0.9);
    EXPECT_EQ(value(c->passes[1], "Amount"), 0.5);
    EXPECT_EQ(c->passes[0].material->find("Amount")->values[0], 0.5);
}

TEST_F(LoaderTest, SeedExampleLoadsWithItsClassAndGenerators) {
    Diagnostics d;
    std::optional<LoadedChain> c =
        loadChains({(test::sourceDir() / "effects" / "SeedExample.pp").string(),
                    (test::sourceDir() / "effects" / "Sepia.pp").string()},
                   format::SearchPaths::forDataDir(test::sourceDir().string()), registries, {}, d);
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(d);
    EXPECT_EQ(c->chains.size(), 2u);
    ASSERT_GE(c->passes.size(), 4u);
    EXPECT_EQ(c->passes[0].name(), "ColorEdgeDetect");
    EXPECT_EQ(c->passes[2].def.className, "PostProcessOldFilm");
    EXPECT_EQ(c->passes[2].params.find("BlipsSampler")->texture.generator, "OldFilmBlips");
    EXPECT_EQ(c->passes[0].format, format::TextureFormat::R8G8B8);
}

TEST_F(LoaderTest, ChainFormatAndPerPassOverride) {
    std::optional<LoadedChain> c = load("<PostProcess Version=\"1\">\n"
                                        "  <General TextureFormat=\"R16G16B16A16F\"/>\n"
                                        "  <Pass Material=\"Plain.mat\"/>\n"
                                        "  <Pass Material=\"Plain.mat\" TextureFormat=\"R8G8B8A8\"/>\n"
                                        "</PostProcess>\n");
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(c->passes[0].format, format::TextureFormat::R16G16B16A16F);
    EXPECT_EQ(c->passes[1].format, format::TextureFormat::R8G8B8A8);
}

TEST_F(LoaderTest, InlinePassOverrideAppliesToThatPassOnly) {
    std::optional<LoadedChain> c = load("<PostProcess Version=\"1\">\n"
                                        "  <Pass Material=\"Tint.mat\">\n"
                                        "    <Float Name=\"EffectWeight\">0.5</Float>\n"
                                        "    <Float Name=\"Amount\">0.125</Float>\n"
                                        "  </Pass>\n"
                                        "  <Pass Material=\"Tint.mat\"/>\n"
                                        "</PostProcess>\n");
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    ASSERT_EQ(c->passes.size(), 2u);
    EXPECT_EQ(value(c->passes[0], "EffectWeight"), 0.5);
    EXPECT_EQ(value(c->passes[0], "Amount"), 0.125);
    EXPECT_FALSE(c->passes[1].params.has("EffectWeight"));
    EXPECT_EQ(value(c->passes[1], "Amount"), 0.5);
    const ParamValue* ew = c->passes[0].params.find("EffectWeight");
    EXPECT_EQ(ew->origin.file, chainPath);
    EXPECT_EQ(ew->origin.line, 3);
    EXPECT_EQ(ew->origin.column, 5);
}

TEST_F(LoaderTest, PPC017InlineOverrideOfTheWrongType) {
    std::optional<LoadedChain> c = load("<PostProcess Version=\"1\">\n"
                                        "  <Pass Material=\"Tint.mat\">\n"
                                        "      <Float2 Name=\"Amount\">0.5 0.5</Float2>\n"
                                        "  </Pass>\n"
                                        "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPC017", Severity::Error, chainPath, 3, 7));
    EXPECT_EQ(diags.errorCount(), 1u);
}

TEST_F(LoaderTest, PPC018InlineOverrideOfAnUndeclaredParameterWarns) {
    std::optional<LoadedChain> c = load("<PostProcess Version=\"1\">\n"
                                        "  <Pass Material=\"Tint.mat\">\n"
                                        "      <Float Name=\"Amuont\">0.5</Float>\n"
                                        "  </Pass>\n"
                                        "</PostProcess>\n");
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPC018", Severity::Warning, chainPath, 3, 7));
    EXPECT_EQ(value(c->passes[0], "Amuont"), 0.5); // still set: the shader may have the uniform
}

TEST_F(LoaderTest, PPM013UnknownTextureGenerator) {
    test::writeFile(dir / "Gen.mat", "<Material Version=\"1\">\n"
                                     "  <Shader Fragment=\"s.frag\"/>\n"
                                     "  <Texture Name=\"Noise\" Create=\"PerlinNoise\" Size=\"64\"/>\n"
                                     "</Material>\n");
    std::optional<LoadedChain> c =
        load("<PostProcess Version=\"1\"><Pass Material=\"Gen.mat\"/></PostProcess>");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(
        hasDiagAt(diags, "PPM013", Severity::Error, (dir / "Gen.mat").lexically_normal().string(), 3, 3));
    EXPECT_NE(diags.all()[0].message.find("OldFilmScratches"), std::string::npos) << diags.all()[0].message;
}

TEST_F(LoaderTest, MaterialErrorsAreReportedOncePerFile) {
    test::writeFile(dir / "Bad.mat", "<Material Version=\"1\">\n"
                                     "  <Shader Fragment=\"s.frag\"/>\n"
                                     "  <Float Name=\"a\">x</Float>\n"
                                     "</Material>\n");
    std::optional<LoadedChain> c = load("<PostProcess Version=\"1\"><Pass Material=\"Bad.mat\"/>"
                                        "<Pass Material=\"Bad.mat\"/></PostProcess>");
    EXPECT_FALSE(c.has_value());
    EXPECT_EQ(diags.all().size(), 1u) << formatDiagnostics(diags);
    EXPECT_TRUE(
        hasDiagAt(diags, "PPM006", Severity::Error, (dir / "Bad.mat").lexically_normal().string(), 3, 19));
}

TEST_F(LoaderTest, SetOverrideByMaterialStemChangesEveryPassOfIt) {
    std::optional<LoadedChain> c = loadThree({{"Tint", "Amount", "0.75"}, {"Tint", "Colour", "0, 0.25 1"}});
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(value(c->passes[0], "Amount"), 0.75);
    EXPECT_EQ(value(c->passes[1], "Amount"), 0.75);
    EXPECT_EQ(c->passes[1].params.find("Colour")->values, (std::vector<double>{0, 0.25, 1}));
    EXPECT_EQ(c->passes[0].params.find("Amount")->origin.file, "--set Tint.Amount");
}

TEST_F(LoaderTest, SetOverrideByPassIndexChangesThatPassOnly) {
    std::optional<LoadedChain> c = loadThree({{"1", "Amount", "0.75"}, {"2", "EffectWeight", "0.25"}});
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(value(c->passes[0], "Amount"), 0.5);
    EXPECT_EQ(value(c->passes[1], "Amount"), 0.75);
    EXPECT_EQ(value(c->passes[2], "EffectWeight"), 0.25);
}

TEST_F(LoaderTest, SetEffectWeightWorksWhenUndeclared) {
    std::optional<LoadedChain> c = loadThree({{"0", "EffectWeight", "0.5"}});
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(value(c->passes[0], "EffectWeight"), 0.5);
    EXPECT_FALSE(c->passes[1].params.has("EffectWeight"));
}

TEST_F(LoaderTest, PPR007OverrideOfAMissingParameter) {
    std::optional<LoadedChain> c = loadThree({{"Tint", "Amuont", "1"}});
    EXPECT_FALSE(c.has_value());
    ASSERT_EQ(diags.all().size(), 1u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPR007", Severity::Error, "--set Tint.Amuont", 0, 0));
    EXPECT_NE(diags.all()[0].message.find("no parameter 'Amuont'"), std::string::npos)
        << diags.all()[0].message;

    Diagnostics d2;
    std::optional<LoadedChain> ok = loadThree();
    ASSERT_TRUE(ok.has_value());
    EXPECT_FALSE(applyOverride(*ok, {"2", "Amount", "1"}, d2)); // Plain has no Amount
    EXPECT_TRUE(hasDiagAt(d2, "PPR007", Severity::Error, "--set 2.Amount", 0, 0));
}

TEST_F(LoaderTest, PPR007UnknownTargets) {
    std::optional<LoadedChain> c = loadThree();
    ASSERT_TRUE(c.has_value());
    Diagnostics d;
    EXPECT_FALSE(applyOverride(*c, {"Tnit", "Amount", "1"}, d));
    EXPECT_TRUE(hasDiagAt(d, "PPR007", Severity::Error, "--set Tnit.Amount", 0, 0));
    EXPECT_FALSE(applyOverride(*c, {"3", "Amount", "1"}, d));
    EXPECT_TRUE(hasDiagAt(d, "PPR007", Severity::Error, "--set 3.Amount", 0, 0));
    EXPECT_EQ(d.errorCount(), 2u);
}

TEST_F(LoaderTest, PPR007BadValuesAndTextures) {
    std::optional<LoadedChain> c = loadThree();
    ASSERT_TRUE(c.has_value());
    Diagnostics d;
    EXPECT_FALSE(applyOverride(*c, {"Tint", "Colour", "1 2"}, d));
    EXPECT_FALSE(applyOverride(*c, {"Tint", "Taps", "2.5"}, d));
    EXPECT_FALSE(applyOverride(*c, {"Tint", "Amount", "nan"}, d));
    EXPECT_FALSE(applyOverride(*c, {"Tint", "Noise", "x.png"}, d));
    EXPECT_EQ(d.errorCount(), 4u) << formatDiagnostics(d);
    for (const Diagnostic& x : d.all()) {
        EXPECT_EQ(x.code, "PPR007");
        EXPECT_EQ(x.location.line, 0);
    }
    EXPECT_EQ(value(c->passes[0], "Amount"), 0.5); // nothing changed
    EXPECT_EQ(c->passes[0].params.find("Colour")->values.size(), 3u);
}

TEST_F(LoaderTest, SetOverrideObeysTheReservedRules) {
    std::optional<LoadedChain> c = loadThree();
    ASSERT_TRUE(c.has_value());
    Diagnostics d;
    EXPECT_FALSE(applyOverride(*c, {"Tint", "ScaleX", "0"}, d));
    EXPECT_TRUE(hasDiagAt(d, "PPM016", Severity::Error, "--set Tint.ScaleX", 0, 0));
    EXPECT_EQ(value(c->passes[0], "ScaleX"), 1.0);
    EXPECT_TRUE(applyOverride(*c, {"Tint", "ScaleX", "0.5"}, d));
    EXPECT_EQ(value(c->passes[1], "ScaleX"), 0.5);
}

TEST_F(LoaderTest, ChainErrorsStopTheLoadButAllFilesAreChecked) {
    const std::string bad =
        test::writeFile(dir / "bad.pp", "<PostProcess Version=\"2\">\n  <Pass/>\n</PostProcess>\n").string();
    const std::string missing = (dir / "missing.pp").string();
    std::optional<LoadedChain> c = loadChains({bad, missing}, paths, registries, {}, diags);
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPV003", Severity::Error, bad, 1, 14));
    EXPECT_TRUE(hasDiagAt(diags, "PPC008", Severity::Error, bad, 2, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPC013", Severity::Error, missing, 0, 0));
}

} // namespace
