// The shader preprocess stage: includes resolved relative to the including file, the line table back to every
// original file, defines and stage macros, and each diagnostic (PPS001, 002, 003, 007, 010, 011) at its line.
#include "shader/ShaderSource.h"

#include "DiagnosticMatchers.h"
#include "TestSupport.h"
#include "base/Diagnostic.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

using ppfx::test::countCode;
using ppfx::test::hasDiagAt;

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::shader;

// Every line of the preprocessed code with the file index and line its origin table gives, read the way
// gpu/ShaderLogMap.cpp reads a driver's line number (1-based, counting every line of the code).
struct MappedLine {
    int source;
    int line;
    std::string text;
};
std::vector<MappedLine> mapLines(const ShaderSource& s) {
    std::vector<MappedLine> out;
    std::istringstream in(s.code);
    std::string text;
    for (std::size_t n = 0; std::getline(in, text); ++n) {
        const LineOrigin o = n < s.lines.size() ? s.lines[n] : LineOrigin{-2, -2};
        out.push_back(MappedLine{o.file, o.line, text});
    }
    return out;
}

const MappedLine* findLine(const std::vector<MappedLine>& lines, const std::string& text) {
    for (const MappedLine& m : lines) {
        if (m.text == text) {
            return &m;
        }
    }
    return nullptr;
}

class ShaderSourceTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = test::scratchDir(std::string("shader-") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    std::string write(const std::string& name, const std::string& text) {
        return test::writeFile(dir / name, text).lexically_normal().string();
    }
    std::optional<ShaderSource> run(const std::string& mainPath, Stage stage = Stage::Fragment,
                                    const std::vector<std::pair<std::string, std::string>>& defines = {}) {
        return preprocessShader(mainPath, stage, defines, paths, diags);
    }

    fs::path dir;
    format::SearchPaths paths;
    Diagnostics diags;
};

TEST_F(ShaderSourceTest, IncludesAreRelativeToTheIncludingFileAndLinesMapBack) {
    const std::string mainPath = write("main.frag", "#version 450 core\n"
                                                    "// comment\n"
                                                    "#include \"lib/a.glsl\"\n"
                                                    "void main() {}\n");
    const std::string aPath = write("lib/a.glsl", "#pragma once\n"
                                                  "float a() { return 1.0; }\n"
                                                  "#include \"b.glsl\"\n"
                                                  "float a2();\n");
    const std::string bPath = write("lib/b.glsl", "float b();\r\nfloat b2();\n");
    write("b.glsl", "float wrongB();\n"); // beside the main file: must not be taken
    std::optional<ShaderSource> s = run(mainPath);
    ASSERT_TRUE(s.has_value()) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty());
    EXPECT_EQ(s->files, (std::vector<std::string>{mainPath, aPath, bPath}));
    EXPECT_EQ(s->code, "#version 450 core\n"
                       "#define PPFX_FRAGMENT 1\n"
                       "\n"
                       "// comment\n"
                       "\n"
                       "float a() { return 1.0; }\n"
                       "float b();\n"
                       "float b2();\n"
                       "float a2();\n"
                       "void main() {}\n");
    const std::vector<MappedLine> lines = mapLines(*s);
    ASSERT_EQ(lines.size(), s->lines.size()); // one origin for every line, no more
    EXPECT_EQ(lines[0].source, -1);           // the runtime's head
    EXPECT_EQ(lines[1].source, -1);
    EXPECT_EQ(s->locate(1, 1).line, 0); // a generated line is the main file as a whole
    EXPECT_EQ(s->locate(1, 1).file, mainPath);
    EXPECT_EQ(s->locate(99, 1).line, 0); // past the end likewise
    EXPECT_EQ(s->locate(7, 5).file, bPath);
    EXPECT_EQ(s->locate(7, 5).line, 1);
    EXPECT_EQ(s->locate(7, 5).column, 5);
    const struct {
        const char* text;
        int source;
        int line;
    } expected[] = {
        {"// comment", 0, 2},  {"float a() { return 1.0; }", 1, 2},
        {"float b();", 2, 1},  {"float b2();", 2, 2},
        {"float a2();", 1, 4}, {"void main() {}", 0, 4},
    };
    for (const auto& e : expected) {
        const MappedLine* m = findLine(lines, e.text);
        ASSERT_NE(m, nullptr) << e.text;
        EXPECT_EQ(m->source, e.source) << e.text;
        EXPECT_EQ(m->line, e.line) << e.text;
    }
    EXPECT_EQ(findLine(lines, "float wrongB();"), nullptr);
}

TEST_F(ShaderSourceTest, DefinesFollowVersionInOrderWithTheStageMacro) {
    const std::string mainPath = write("v.vert", "void main() {}\n");
    std::optional<ShaderSource> s = run(mainPath, Stage::Vertex, {{"TAPS", "4"}, {"A", "vec2(1, 2)"}});
    ASSERT_TRUE(s.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(s->stage, Stage::Vertex);
    EXPECT_EQ(s->code, "#version 450 core\n"
                       "#define TAPS 4\n"
                       "#define A vec2(1, 2)\n"
                       "#define PPFX_VERTEX 1\n"
                       "void main() {}\n");
    EXPECT_EQ(s->defines.size(), 2u);
}

TEST_F(ShaderSourceTest, IncludeFallsBackToShaderRoots) {
    const std::string lib = test::writeFile(dir / "roots" / "common" / "x.glsl", "float x();\n").string();
    paths.shaderRoots = {(dir / "roots").string()};
    const std::string mainPath = write("sub/main.frag", "#include <common/x.glsl>\nvoid main() {}\n");
    std::optional<ShaderSource> s = run(mainPath);
    ASSERT_TRUE(s.has_value()) << formatDiagnostics(diags);
    ASSERT_EQ(s->files.size(), 2u);
    EXPECT_EQ(fs::path(s->files[1]), fs::path(lib).lexically_normal());
    EXPECT_NE(s->code.find("\nfloat x();\nvoid main() {}\n"), std::string::npos) << s->code;
    EXPECT_EQ(s->locate(3, 1).file, s->files[1]);
    EXPECT_EQ(s->locate(4, 1).line, 2);
}

TEST_F(ShaderSourceTest, PragmaOnceIncludesOnceOtherwiseRepeated) {
    write("once.glsl", "#pragma once\nfloat once();\n");
    write("twice.glsl", "float twice();\n");
    const std::string mainPath = write("main.frag", "#include \"once.glsl\"\n#include \"once.glsl\"\n"
                                                    "#include \"twice.glsl\"\n#include \"twice.glsl\"\n");
    std::optional<ShaderSource> s = run(mainPath);
    ASSERT_TRUE(s.has_value()) << formatDiagnostics(diags);
    std::size_t onceCount = 0;
    std::size_t twiceCount = 0;
    for (const MappedLine& m : mapLines(*s)) {
        onceCount += m.text == "float once();" ? 1 : 0;
        twiceCount += m.text == "float twice();" ? 1 : 0;
    }
    EXPECT_EQ(onceCount, 1u);
    EXPECT_EQ(twiceCount, 2u);
}

TEST_F(ShaderSourceTest, PPS001MissingInclude) {
    const std::string mainPath = write("main.frag", "float f();\n"
                                                    "  #include \"nope.glsl\"\n"
                                                    "#include \"lib/none.glsl\"\n");
    std::optional<ShaderSource> s = run(mainPath);
    EXPECT_FALSE(s.has_value());
    EXPECT_EQ(diags.errorCount(), 2u); // both reported at once
    EXPECT_TRUE(hasDiagAt(diags, "PPS001", Severity::Error, mainPath, 2, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPS001", Severity::Error, mainPath, 3, 1));
}

TEST_F(ShaderSourceTest, PPS002IncludeCycle) {
    const std::string mainPath = write("main.frag", "#include \"a.glsl\"\nvoid main() {}\n");
    write("a.glsl", "float a();\n#include \"b.glsl\"\n");
    const std::string bPath = write("b.glsl", "float b();\n\n#include \"a.glsl\"\n");
    std::optional<ShaderSource> s = run(mainPath);
    EXPECT_FALSE(s.has_value());
    ASSERT_EQ(diags.all().size(), 1u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPS002", Severity::Error, bPath, 3, 1));
    EXPECT_FALSE(diags.all()[0].notes.empty());
}

TEST_F(ShaderSourceTest, PPS002SelfInclude) {
    const std::string mainPath = write("main.frag", "\n#include \"main.frag\"\n");
    std::optional<ShaderSource> s = run(mainPath);
    EXPECT_FALSE(s.has_value());
    ASSERT_EQ(diags.all().size(), 1u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPS002", Severity::Error, mainPath, 2, 1));
}

TEST_F(ShaderSourceTest, PPS003IncludesDeeperThan32) {
    // main -> d1 -> ... -> d32 is allowed; one more level is not.
    for (int k = 1; k <= 33; ++k) {
        write("ok/d" + std::to_string(k) + ".glsl",
              k < 32 ? "#include \"d" + std::to_string(k + 1) + ".glsl\"\n" : "float deepest();\n");
        write("deep/d" + std::to_string(k) + ".glsl",
              k < 33 ? "#include \"d" + std::to_string(k + 1) + ".glsl\"\n" : "float deepest();\n");
    }
    const std::string okMain = write("ok/main.frag", "#include \"d1.glsl\"\n");
    std::optional<ShaderSource> ok = run(okMain);
    ASSERT_TRUE(ok.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(ok->files.size(), 33u);
    EXPECT_NE(ok->code.find("float deepest();"), std::string::npos);

    const std::string deepMain = write("deep/main.frag", "#include \"d1.glsl\"\n");
    std::optional<ShaderSource> deep = run(deepMain);
    EXPECT_FALSE(deep.has_value());
    ASSERT_EQ(diags.all().size(), 1u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPS003", Severity::Error,
                          (dir / "deep" / "d32.glsl").lexically_normal().string(), 1, 1));
}

TEST_F(ShaderSourceTest, PPS007MalformedInclude) {
    const std::string mainPath = write("main.frag", "#include a.glsl\n"
                                                    "#include \"a.glsl\n"
                                                    "   #include\n"
                                                    "#include <a.glsl\n");
    std::optional<ShaderSource> s = run(mainPath);
    EXPECT_FALSE(s.has_value());
    EXPECT_EQ(diags.errorCount(), 4u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPS007", Severity::Error, mainPath, 1, 1));
    EXPECT_TRUE(hasDiagAt(diags, "PPS007", Severity::Error, mainPath, 2, 1));
    EXPECT_TRUE(hasDiagAt(diags, "PPS007", Severity::Error, mainPath, 3, 4));
    EXPECT_TRUE(hasDiagAt(diags, "PPS007", Severity::Error, mainPath, 4, 1));
}

TEST_F(ShaderSourceTest, PPS010UnsupportedVersion) {
    const std::string mainPath = write("main.frag", "#version 330 core\nvoid main() {}\n");
    EXPECT_FALSE(run(mainPath).has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPS010", Severity::Error, mainPath, 1, 1));

    Diagnostics d2;
    const std::string compat = write("compat.frag", "// header\n  #version 450 compatibility\n");
    EXPECT_FALSE(preprocessShader(compat, Stage::Fragment, {}, paths, d2).has_value());
    EXPECT_TRUE(hasDiagAt(d2, "PPS010", Severity::Error, compat, 2, 3));
}

TEST_F(ShaderSourceTest, PPS010VersionOnlyAtTheTopOfTheMainFile) {
    write("inc.glsl", "#version 450 core\n");
    const std::string mainPath = write("main.frag", "#include \"inc.glsl\"\n");
    EXPECT_FALSE(run(mainPath).has_value());
    EXPECT_TRUE(
        hasDiagAt(diags, "PPS010", Severity::Error, (dir / "inc.glsl").lexically_normal().string(), 1, 1));

    Diagnostics d2;
    const std::string late = write("late.frag", "float x;\n#version 450\n");
    EXPECT_FALSE(preprocessShader(late, Stage::Fragment, {}, paths, d2).has_value());
    EXPECT_TRUE(hasDiagAt(d2, "PPS010", Severity::Error, late, 2, 1));
}

TEST_F(ShaderSourceTest, Version450IsAccepted) {
    for (const char* v : {"#version 450\n", "#version 450 core  \n", "// c\n\n#version 450 core\r\n"}) {
        Diagnostics d;
        std::optional<ShaderSource> s = preprocessShaderText(
            (dir / "x.frag").string(), std::string(v) + "void main() {}\n", Stage::Fragment, {}, paths, d);
        ASSERT_TRUE(s.has_value()) << v << formatDiagnostics(d);
        // Only the runtime's #version remains.
        EXPECT_EQ(s->code.find("#version"), 0u);
        EXPECT_EQ(s->code.find("#version", 1), std::string::npos);
    }
}

TEST_F(ShaderSourceTest, PPS011ShaderFileUnreadable) {
    const SourceLocation from{"m.mat", 2, 11};
    const std::string missing = (dir / "none.frag").string();
    std::optional<ShaderSource> s = preprocessShader(missing, Stage::Fragment, {}, paths, diags, from);
    EXPECT_FALSE(s.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPS011", Severity::Error, "m.mat", 2, 11));
    Diagnostics d2;
    EXPECT_FALSE(preprocessShader(missing, Stage::Fragment, {}, paths, d2).has_value());
    EXPECT_TRUE(hasDiagAt(d2, "PPS011", Severity::Error, missing, 0, 0));
}

TEST_F(ShaderSourceTest, FormatDiagnosticPointsAtTheIncludedFile) {
    const std::string mainPath = write("main.frag", "#include \"a.glsl\"\n");
    const std::string aPath = write("a.glsl", "\n\n #include \"zz.glsl\"\n");
    EXPECT_FALSE(run(mainPath).has_value());
    ASSERT_EQ(diags.all().size(), 1u);
    // Where it looked, in order: beside the including file, then each shader root.
    EXPECT_EQ(formatDiagnostic(diags.all()[0]),
              aPath + ":3:2: error[PPS001]: include file not found: 'zz.glsl'\n  note: looked for " +
                  (dir / "zz.glsl").lexically_normal().string() + "\n");
}

TEST_F(ShaderSourceTest, PPS001ListsEveryPlaceSearchedInOrder) {
    paths.shaderRoots = {(dir / "rootA").string(), (dir / "rootB").string(), (dir / "rootA").string()};
    const std::string mainPath = write("sub/main.frag", "#include \"lib/x.glsl\"\n");
    EXPECT_FALSE(run(mainPath).has_value());
    ASSERT_EQ(diags.all().size(), 1u);
    const std::vector<Diagnostic>& notes = diags.all()[0].notes;
    ASSERT_EQ(notes.size(), 3u); // rootA once
    EXPECT_EQ(notes[0].message, "looked for " + (dir / "sub/lib/x.glsl").lexically_normal().string());
    EXPECT_EQ(notes[1].message, "looked for " + (dir / "rootA/lib/x.glsl").lexically_normal().string());
    EXPECT_EQ(notes[2].message, "looked for " + (dir / "rootB/lib/x.glsl").lexically_normal().string());
}

// An #include in a branch the compiler will not take is not expanded: its #pragma once must not hide the
// file from a later include that is taken (BoxDown.frag without BLOOM lost finite.glsl, which the epilogue
// needs), and a missing file there is no error, as in C.
TEST_F(ShaderSourceTest, IncludesInBranchesNotTakenAreLeftOut) {
    write("once.glsl", "#pragma once\nfloat once();\n");
    const std::string mainPath = write("main.frag", "#ifdef BLOOM\n"
                                                    "#include \"once.glsl\"\n"
                                                    "#include \"missing.glsl\"\n"
                                                    "#endif\n"
                                                    "#if TAPS > 2 && defined(PPFX_FRAGMENT)\n"
                                                    "#include \"once.glsl\"\n"
                                                    "#endif\n");
    std::optional<ShaderSource> s = run(mainPath, Stage::Fragment, {{"TAPS", "3"}});
    ASSERT_TRUE(s.has_value()) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
    EXPECT_NE(s->code.find("float once();"), std::string::npos) << s->code;
    // The head's 3 lines, main.frag's 6 (the include taken has no line of its own, those left out are blank)
    // and once.glsl's 2.
    EXPECT_EQ(s->lines.size(), 3u + 6u + 2u);
    // With BLOOM the first include takes the file and the second finds it done; the missing one is an error.
    diags = Diagnostics();
    EXPECT_FALSE(run(mainPath, Stage::Fragment, {{"BLOOM", "1"}, {"TAPS", "3"}}).has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPS001", Severity::Error, mainPath, 3, 1)) << formatDiagnostics(diags);
}

} // namespace
