// Parameters against uniforms (runtime/UniformCoverage.h): the silent mistakes PPS013 and PPS014 report, at
// the parameter's element and at the uniform's declaration, and what they must not report (the runtime's
// names, annotations, PixelKernel feeding TexelKernel, uniforms in branches not taken).
#include "runtime/UniformCoverage.h"

#include "DiagnosticMatchers.h"
#include "TestSupport.h"
#include "classes/Builtins.h"
#include "effects/DeferredClasses.h"

#include <gtest/gtest.h>

namespace {

using namespace ppfx;
using namespace ppfx::runtime;
using ppfx::test::countCode;
using ppfx::test::hasDiagAt;

class UniformCoverageTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = test::scratchDir(std::string("coverage-") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        effects::registerBuiltins(registries);
        deferred::registerDeferredClasses(registries);
    }
    std::string write(const std::string& name, const std::string& text) {
        return test::writeFile(dir / name, text).lexically_normal().string();
    }
    // One pass of m.mat (the material text's parameters) over s.frag, checked.
    void check(const std::string& shader, const std::string& params, int passes = 1) {
        shaderPath = write("s.frag", shader);
        matPath = write("m.mat", "<Material Version=\"1\">\n"
                                 "  <Shader Fragment=\"s.frag\"/>\n" +
                                     params + "</Material>\n");
        std::string chain = "<PostProcess Version=\"1\">\n";
        for (int i = 0; i < passes; ++i) {
            chain += "  <Pass Material=\"m.mat\"/>\n";
        }
        const std::string chainPath = write("c.pp", chain + "</PostProcess>\n");
        std::optional<LoadedChain> c = loadChains({chainPath}, paths, registries, {}, diags);
        ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
        ASSERT_FALSE(diags.hasErrors()) << formatDiagnostics(diags);
        checkUniformCoverage(*c, paths, diags);
    }
    std::string message(const char* code) const {
        for (const Diagnostic& d : diags.all()) {
            if (d.code == code) {
                return d.message;
            }
        }
        return {};
    }

    std::filesystem::path dir;
    format::SearchPaths paths = format::SearchPaths::defaults(); // the built-in vertex shader
    Registries registries;
    Diagnostics diags;
    std::string shaderPath;
    std::string matPath;
};

constexpr const char* kHead = "uniform sampler2D SourceColor;\n"
                              "in vec2 vTexCoord;\n"
                              "out vec4 fragColor;\n";

TEST_F(UniformCoverageTest, AMisspeltParameterAndTheUniformItLeavesUnset) {
    check(std::string(kHead) + "uniform float Softness;\n" // line 4, column 15
                               "void main() { fragColor = texture(SourceColor, vTexCoord) * Softness; }\n",
          "  <Float Name=\"Softnes\">0.5</Float>\n"); // line 3, column 3
    EXPECT_TRUE(hasDiagAt(diags, "PPS013", Severity::Warning, matPath, 3, 3));
    EXPECT_NE(message("PPS013").find("did you mean 'Softness'?"), std::string::npos) << message("PPS013");
    EXPECT_TRUE(hasDiagAt(diags, "PPS014", Severity::Warning, shaderPath, 4, 15));
    EXPECT_NE(message("PPS014").find("it stays 0 (did you mean 'Softnes'?)"), std::string::npos)
        << message("PPS014");
    EXPECT_EQ(diags.warningCount(), 2u);
}

TEST_F(UniformCoverageTest, TheRuntimesNamesAndAnnotationsAreNoFault) {
    check(std::string(kHead) + "uniform sampler2D SceneColor;\n"
                               "uniform vec2 TargetDimension;\n"
                               "uniform float EffectWeight;\n"
                               "uniform vec2 ppfx_SourceSize;\n"
                               "uniform vec2 TexelKernel[2];\n"
                               "void main() { fragColor = texture(SourceColor, vTexCoord + TexelKernel[1]) *"
                               " EffectWeight + texture(SceneColor, TargetDimension / ppfx_SourceSize); }\n",
          "  <Float Name=\"ScaleX\">0.5</Float>\n"
          "  <Float2 Name=\"PixelKernel[0]\">1 0</Float2>\n"
          "  <Float2 Name=\"PixelKernel[1]\">0 1</Float2>\n");
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
}

TEST_F(UniformCoverageTest, TexelKernelWithoutPixelKernelStaysZero) {
    check(std::string(kHead) +
              "uniform vec2 TexelKernel[2];\n"
              "void main() { fragColor = texture(SourceColor, vTexCoord + TexelKernel[0]); }\n",
          "");
    EXPECT_TRUE(hasDiagAt(diags, "PPS014", Severity::Warning, shaderPath, 4, 14));
    EXPECT_NE(message("PPS014").find("PixelKernel"), std::string::npos);
}

TEST_F(UniformCoverageTest, ArraysGivenInPartOrBeyondTheirSize) {
    check(std::string(kHead) + "uniform float W[3];\n"
                               "void main() { fragColor = vec4(W[0] + W[1] + W[2]); }\n",
          "  <Float Name=\"W[0]\">1</Float>\n"
          "  <Float Name=\"W[1]\">1</Float>\n"
          "  <Float Name=\"W[2]\">1</Float>\n"
          "  <Float Name=\"W[3]\">1</Float>\n");
    // W[3] is the fourth element of a three-element array.
    EXPECT_TRUE(hasDiagAt(diags, "PPS013", Severity::Warning, matPath, 6, 3));
    EXPECT_EQ(diags.warningCount(), 1u) << formatDiagnostics(diags);
    EXPECT_NE(message("PPS013").find("beyond the shader's array 'float W[3]'"), std::string::npos);
    diags = Diagnostics();
    check(std::string(kHead) + "uniform float W[3];\n"
                               "void main() { fragColor = vec4(W[0] + W[1] + W[2]); }\n",
          "  <Float Name=\"W[0]\">1</Float>\n"
          "  <Float Name=\"W[1]\">1</Float>\n");
    EXPECT_TRUE(hasDiagAt(diags, "PPS014", Severity::Warning, shaderPath, 4, 15));
    EXPECT_NE(message("PPS014").find("gets 2 element(s)"), std::string::npos) << message("PPS014");
}

TEST_F(UniformCoverageTest, AUniformDeclaredButNeverReadChangesNothing) {
    check(std::string(kHead) + "uniform float Gain;\n"
                               "uniform float Unset;\n" // never read either: nothing to say
                               "void main() { fragColor = texture(SourceColor, vTexCoord); }\n",
          "  <Float Name=\"Gain\">2</Float>\n");
    EXPECT_TRUE(hasDiagAt(diags, "PPS013", Severity::Warning, matPath, 3, 3));
    EXPECT_NE(message("PPS013").find("declares but never reads"), std::string::npos);
    EXPECT_EQ(diags.warningCount(), 1u) << formatDiagnostics(diags);
}

TEST_F(UniformCoverageTest, AUniformInABranchNotTakenIsNoUniform) {
    check(std::string(kHead) + "#ifdef BLOOM\n"
                               "uniform float Bloom;\n"
                               "#endif\n"
                               "void main() { fragColor = texture(SourceColor, vTexCoord)\n"
                               "#ifdef BLOOM\n"
                               " * Bloom\n"
                               "#endif\n"
                               "; }\n",
          "  <Float Name=\"Bloom\">2</Float>\n");
    EXPECT_TRUE(hasDiagAt(diags, "PPS013", Severity::Warning, matPath, 3, 3));
    EXPECT_EQ(diags.warningCount(), 1u) << formatDiagnostics(diags);
}

TEST_F(UniformCoverageTest, AMaterialOfSeveralPassesIsReportedOnce) {
    check(std::string(kHead) + "uniform vec3 Tint;\n"
                               "void main() { fragColor = vec4(Tint, 1); }\n",
          "", 3);
    EXPECT_EQ(countCode(diags, "PPS014"), 1u) << formatDiagnostics(diags);
}

TEST_F(UniformCoverageTest, TheLibrarysEffectsAreClean) {
    for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() / "effects")) {
        if (e.path().extension() != ".pp") {
            continue;
        }
        Diagnostics d;
        std::optional<LoadedChain> c = loadChains({e.path().string()}, paths, registries, {}, d);
        ASSERT_TRUE(c.has_value()) << formatDiagnostics(d);
        checkUniformCoverage(*c, paths, d);
        EXPECT_EQ(d.warningCount(), 0u) << e.path() << "\n" << formatDiagnostics(d);
    }
}

} // namespace
