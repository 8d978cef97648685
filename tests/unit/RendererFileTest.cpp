// The scene-renderer file: the default file equals the built-in default, users reorder, disable and
// parametrize passes, and every problem gets its code at its position.
#include "renderer/RendererFile.h"

#include "DiagnosticMatchers.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

class RendererFileTest : public ::testing::Test {
protected:
    std::optional<deferred::RendererDef> parse(const std::string& body) {
        path = (scratchDir("sr") / "r.sr").string();
        writeFile(path, "<SceneRenderer Version=\"1\">\n" + body + "</SceneRenderer>\n");
        return deferred::parseRendererFile(path, format::SearchPaths::forDataDir(sourceDir().string()),
                                           diags);
    }
    std::string path;
    Diagnostics diags;
};

TEST_F(RendererFileTest, TheShippedDefaultFileIsTheBuiltInDefault) {
    const auto paths = format::SearchPaths::forDataDir(sourceDir().string());
    auto file = deferred::parseRendererFile((sourceDir() / "deferred/Deferred.sr").string(), paths, diags);
    ASSERT_TRUE(file) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
    const deferred::RendererDef builtIn = deferred::defaultRenderer();
    ASSERT_EQ(file->passes.size(), builtIn.passes.size());
    for (std::size_t i = 0; i < builtIn.passes.size(); ++i) {
        EXPECT_EQ(file->passes[i].type->name, builtIn.passes[i].type->name);
        EXPECT_EQ(file->passes[i].enabled, builtIn.passes[i].enabled) << builtIn.passes[i].type->name;
    }
    EXPECT_EQ(file->passes.front().type->name, "GBuffer");
    EXPECT_EQ(file->precision, deferred::GBufferPrecision::Half);
    // The seed's order of the twelve passes.
    const char* order[] = {"GBuffer", "HBAO",     "HDAO",   "Ambient", "Glow",   "Lighting",
                           "GodRays", "DepthFog", "EdgeAA", "DOF",     "EndHDR", "GBufferDebug"};
    for (std::size_t i = 0; i < 12; ++i) {
        EXPECT_EQ(deferred::passCatalogue()[i].name, order[i]);
    }
}

TEST_F(RendererFileTest, PassesAreReorderedDisabledAndParametrized) {
    auto r =
        parse("  <General GBuffer=\"FP32\"/>\n"
              "  <Pass Type=\"GBuffer\" Flags=\"NoNormalMap | NoStencil\"/>\n"
              "  <Pass Type=\"EndHDR\"><Float Name=\"Key\">0.18</Float></Pass>\n"
              "  <Pass Type=\"DepthFog\" Mode=\"Exponential2\"><Float Name=\"FogDensity\">3</Float></Pass>\n"
              "  <Pass Type=\"HBAO\" Enabled=\"false\"/>\n");
    ASSERT_TRUE(r) << formatDiagnostics(diags);
    ASSERT_EQ(r->passes.size(), 4u);
    EXPECT_EQ(r->precision, deferred::GBufferPrecision::Float);
    EXPECT_TRUE(r->passes[0].hasFlag("NoNormalMap"));
    EXPECT_TRUE(r->passes[0].hasFlag("NoStencil"));
    EXPECT_EQ(r->passes[1].type->name, "EndHDR");
    EXPECT_DOUBLE_EQ(r->passes[1].parameter("Key")->values[0], 0.18);
    EXPECT_DOUBLE_EQ(r->passes[1].parameter("WhiteLevel")->values[0], 100.0); // defaults stay
    EXPECT_DOUBLE_EQ(r->passes[1].parameter("Gamma")->values[0], 2.2);
    EXPECT_EQ(r->passes[2].choices.at("Mode"), "Exponential2");
    EXPECT_TRUE(r->passes[2].enabled); // named in the file: enabled, though off by default
    EXPECT_FALSE(r->passes[3].enabled);
}

TEST_F(RendererFileTest, EveryProblemAtItsPosition) {
    auto r = parse("  <General GBuffer=\"FP8\"/>\n"                                        // 2
                   "  <Pass Type=\"GBuffer\" Flags=\"NoMagic\"/>\n"                        // 3
                   "  <Pass Type=\"Bloom\"/>\n"                                            // 4
                   "  <Pass Type=\"EndHDR\"><Float Name=\"Exposure\">1</Float></Pass>\n"   // 5
                   "  <Pass Type=\"HBAO\"><Float2 Name=\"AORadius\">1 2</Float2></Pass>\n" // 6
                   "  <Pass Type=\"DepthFog\" Mode=\"Cubic\" Enabled=\"maybe\"/>\n"        // 7
                   "  <Pass Type=\"HDAO\"/>\n"                                             // 8
                   "  <Pass Type=\"HBAO\"/>\n"                                             // 9
                   "  <Pipeline/>\n"                                                       // 10
                   "  <Pass Type=\"Glow\" Colour=\"red\"/>\n");                            // 11
    EXPECT_FALSE(r);
    EXPECT_TRUE(hasDiagAt(diags, "PPD028", Severity::Error, path, 2, 12));
    EXPECT_TRUE(hasDiagAt(diags, "PPD023", Severity::Error, path, 3, 24));
    EXPECT_TRUE(hasDiagAt(diags, "PPD021", Severity::Error, path, 4, 9));
    EXPECT_TRUE(hasDiagAt(diags, "PPD022", Severity::Error, path, 5, 23));
    EXPECT_TRUE(hasDiagAt(diags, "PPD022", Severity::Error, path, 6, 21));
    EXPECT_TRUE(hasDiagAt(diags, "PPD024", Severity::Error, path, 7, 25));
    EXPECT_TRUE(hasDiagAt(diags, "PPD024", Severity::Error, path, 7, 38));
    EXPECT_TRUE(hasDiagAt(diags, "PPD027", Severity::Error, path, 8, 3)); // HBAO and HDAO both enabled
    EXPECT_TRUE(hasDiagAt(diags, "PPD027", Severity::Error, path, 9, 3)); // HBAO twice
    EXPECT_TRUE(hasDiagAt(diags, "PPD025", Severity::Error, path, 10, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPD026", Severity::Warning, path, 11, 21));
}

TEST_F(RendererFileTest, GBufferMustComeFirstAndExist) {
    EXPECT_FALSE(parse("  <Pass Type=\"Ambient\"/>\n  <Pass Type=\"GBuffer\"/>\n"));
    EXPECT_TRUE(hasDiagAt(diags, "PPD027", Severity::Error, path, 2, 3));
    Diagnostics fresh;
    diags = fresh;
    EXPECT_FALSE(parse("  <Pass Type=\"GBuffer\" Enabled=\"false\"/>\n"));
    EXPECT_TRUE(diags.has("PPD027"));
    Diagnostics again;
    diags = again;
    EXPECT_FALSE(parse("  <Pass/>\n"));
    EXPECT_TRUE(hasDiagAt(diags, "PPD021", Severity::Error, path, 2, 3));
}

TEST_F(RendererFileTest, RootVersionAndUnreadableFile) {
    path = (scratchDir("sr2") / "x.sr").string();
    writeFile(path, "<Renderer Version=\"1\"/>\n");
    EXPECT_FALSE(deferred::parseRendererFile(path, {}, diags));
    EXPECT_TRUE(hasDiagAt(diags, "PPD020", Severity::Error, path, 1, 1));
    EXPECT_FALSE(deferred::parseRendererFile(path + ".missing", {}, diags));
    EXPECT_TRUE(diags.has("PPD029"));
    writeFile(path, "<SceneRenderer Version=\"2\"><Pass Type=\"GBuffer\"/></SceneRenderer>\n");
    EXPECT_FALSE(deferred::parseRendererFile(path, {}, diags));
    EXPECT_TRUE(diags.has("PPV003"));
}

} // namespace
} // namespace ppfx::test
