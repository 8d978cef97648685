// A driver's compile log mapped back to the files that hold each fault (gpu/ShaderLogMap.h), for every log
// form gpu/DriverLogLine.h reads. The logs are written here as the drivers write them; the line numbers they
// carry are positions in the preprocessed code, counted by hand from the files below.
#include "gpu/ShaderLogMap.h"

#include "DiagnosticMatchers.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

namespace {

using namespace ppfx;
using ppfx::test::hasDiagAt;

class ShaderLogMapTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto dir = test::scratchDir("shader-log-map");
        // lib.glsl line 3 col 12 holds the fault the logs below point at.
        lib = test::writeFile(dir / "lib.glsl", "// helpers\n"
                                                "float helper() {\n"
                                                "    return undeclaredName;\n"
                                                "}\n")
                  .lexically_normal()
                  .string();
        mainPath = test::writeFile(dir / "main.frag", "out vec4 fragColor;\n"
                                                      "uniform sampler2D SourceColor;\n"
                                                      "#include \"lib.glsl\"\n"
                                                      "void main() { fragColor = vec4(helper()); }\n")
                       .lexically_normal()
                       .string();
        Diagnostics d;
        auto s = shader::preprocessShader(mainPath, shader::Stage::Fragment, {{"TAPS", "4"}}, paths, d);
        ASSERT_TRUE(s.has_value()) << formatDiagnostics(d);
        source = std::move(*s);
        // The code: #version, #define TAPS, #define PPFX_FRAGMENT (3 lines), main.frag lines 1-2 (code lines
        // 4-5), lib.glsl lines 1-4 (6-9), main.frag line 4 (10).
        ASSERT_EQ(source.lines.size(), 10u);
    }
    void map(const std::string& log, Severity sev = Severity::Error) {
        gpu::mapShaderLog(log, source, "PPS004", sev, diags);
    }

    format::SearchPaths paths;
    std::string lib;
    std::string mainPath;
    shader::ShaderSource source;
    Diagnostics diags;
};

// Mesa's semantic errors carry source string 0 whatever the #line directives said: the line alone must place
// them (a #line map put this one at main.frag:3:12, the #include line).
TEST_F(ShaderLogMapTest, MesaSemanticErrorWithSourceStringZeroIsInTheInclude) {
    map("0:8(12): error: `undeclaredName' undeclared\n");
    EXPECT_TRUE(hasDiagAt(diags, "PPS004", Severity::Error, lib, 3, 12)) << formatDiagnostics(diags);
    EXPECT_EQ(diags.errorCount(), 1u);
}

TEST_F(ShaderLogMapTest, MesaSyntaxErrorWithItsSourceStringIsInTheInclude) {
    map("1:8(27): error: syntax error, unexpected ';'\n");
    EXPECT_TRUE(hasDiagAt(diags, "PPS004", Severity::Error, lib, 3, 27)) << formatDiagnostics(diags);
}

TEST_F(ShaderLogMapTest, MesaWarningsAndInfoStayWarnings) {
    map("0:5(1): warning: `SourceColor' unused\n0:10(3): info: loop unrolled\n", Severity::Warning);
    EXPECT_TRUE(hasDiagAt(diags, "PPS005", Severity::Warning, mainPath, 2, 1)) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPS005", Severity::Warning, mainPath, 4, 3)) << formatDiagnostics(diags);
    EXPECT_EQ(diags.errorCount(), 0u);
}

TEST_F(ShaderLogMapTest, NvidiaFormHasNoColumn) {
    map("0(8) : error C1008: undefined variable \"undeclaredName\"\n");
    EXPECT_TRUE(hasDiagAt(diags, "PPS004", Severity::Error, lib, 3, 0)) << formatDiagnostics(diags);
}

TEST_F(ShaderLogMapTest, AWarningInAFailedCompileStaysAWarning) {
    map("0(9) : warning C7050: \"x\" might be used before being initialized\n0:10(5): error: bad\n");
    EXPECT_TRUE(hasDiagAt(diags, "PPS005", Severity::Warning, lib, 4, 0)) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPS004", Severity::Error, mainPath, 4, 5)) << formatDiagnostics(diags);
}

TEST_F(ShaderLogMapTest, GeneratedAndOutOfRangeLinesAreTheMainFileAsAWhole) {
    map("0:2(9): error: in the head\n0:4000(1): error: past the end\n");
    EXPECT_TRUE(hasDiagAt(diags, "PPS004", Severity::Error, mainPath, 0, 0)) << formatDiagnostics(diags);
    EXPECT_EQ(diags.errorCount(), 2u);
}

TEST_F(ShaderLogMapTest, UnreadLinesBecomeNotesOfThePreviousMessage) {
    map("0:8(12): error: `undeclaredName' undeclared\n  (more detail)\n");
    ASSERT_EQ(diags.all().size(), 1u);
    ASSERT_EQ(diags.all()[0].notes.size(), 1u);
    EXPECT_EQ(diags.all()[0].notes[0].message, "  (more detail)");
}

TEST_F(ShaderLogMapTest, ALogOfNoKnownFormIsReportedAtTheMainFile) {
    map("something the driver said\n");
    EXPECT_TRUE(hasDiagAt(diags, "PPS004", Severity::Error, mainPath, 0, 0)) << formatDiagnostics(diags);
}

} // namespace
