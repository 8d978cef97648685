// The uniforms of a shader read from its text (shader/UniformScan.h): declarations at global scope in the
// branches the preprocessor takes with the material's defines, array sizes through macros, and the #if
// expressions, each value below worked out by hand from C's rules.
#include "shader/UniformScan.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

namespace {

using namespace ppfx;
using namespace ppfx::shader;

std::optional<long long> eval(const char* e, std::vector<std::pair<std::string, std::string>> m = {}) {
    return evaluateCondition(e, m);
}

TEST(UniformScanTest, ConditionArithmeticAndPrecedence) {
    EXPECT_EQ(eval("1 + 2 * 3"), 7);
    EXPECT_EQ(eval("(1 + 2) * 3"), 9);
    EXPECT_EQ(eval("10 / 3 - 10 % 3"), 2);
    EXPECT_EQ(eval("1 << 4 >> 2"), 4);
    EXPECT_EQ(eval("2 < 3 && 3 <= 3 && !(4 > 5) && 5 >= 5 && 1 != 2 && 2 == 2"), 1);
    EXPECT_EQ(eval("0 || 0"), 0);
    EXPECT_EQ(eval("6 & 3 | 8 ^ 1"), 11); // (6 & 3) | (8 ^ 1) = 2 | 9
    EXPECT_EQ(eval("-3 + ~0"), -4);
    EXPECT_EQ(eval("0x10 + 010 + 3u"), 27);
}

TEST(UniformScanTest, ConditionMacrosAndDefined) {
    const std::vector<std::pair<std::string, std::string>> m = {
        {"TAPS", "4"}, {"TWICE", "TAPS * 2"}, {"ON", ""}};
    EXPECT_EQ(eval("TAPS > 3", m), 1);
    EXPECT_EQ(eval("TWICE", m), 8);
    EXPECT_EQ(eval("defined(ON) && defined TAPS && !defined(OFF)", m), 1);
    EXPECT_EQ(eval("UNKNOWN + 1", m), 1);    // an identifier that is no macro is 0
    EXPECT_FALSE(eval("ON", m).has_value()); // an empty replacement is no expression
    EXPECT_FALSE(eval("1 / 0").has_value());
    EXPECT_FALSE(eval("1 +").has_value());
    EXPECT_FALSE(eval("(1").has_value());
    EXPECT_FALSE(eval("1 ? 2 : 3").has_value()); // not evaluated: the scan says it is unsure instead
}

TEST(UniformScanTest, NestingIsBoundedNotTheStack) {
    const auto nested = [](std::size_t n) {
        return std::string(n, '(') + "1" + std::string(n, ')');
    };
    EXPECT_EQ(evaluateCondition(nested(200), {}), 1);
    EXPECT_FALSE(evaluateCondition(nested(100000), {}).has_value());
    EXPECT_FALSE(evaluateCondition(std::string(100000, '!') + "0", {}).has_value());
}

TEST(UniformScanTest, ASelfReferringMacroEndsUnevaluated) {
    EXPECT_FALSE(eval("A", {{"A", "A + 1"}}).has_value());
}

class UniformScanFileTest : public ::testing::Test {
protected:
    std::vector<UniformDecl> scan(const std::string& text,
                                  const std::vector<std::pair<std::string, std::string>>& defines = {}) {
        const auto dir = test::scratchDir("uniform-scan");
        const std::string path = test::writeFile(dir / "s.frag", text).string();
        Diagnostics d;
        std::optional<ShaderSource> s = preprocessShader(path, Stage::Fragment, defines, paths, d);
        EXPECT_TRUE(s.has_value()) << formatDiagnostics(d);
        source = s.value_or(ShaderSource{});
        return declaredUniforms(source);
    }
    static const UniformDecl* find(const std::vector<UniformDecl>& u, const std::string& name) {
        for (const UniformDecl& d : u) {
            if (d.name == name) {
                return &d;
            }
        }
        return nullptr;
    }
    format::SearchPaths paths;
    ShaderSource source;
};

TEST_F(UniformScanFileTest, DeclarationsWithQualifiersListsArraysAndLayouts) {
    const auto u = scan("layout(location = 0) uniform highp float A;\n"
                        "uniform vec2 B[3], C;\n"
                        "uniform vec3 D = vec3(1, 2, 3), E;\n"
                        "uniform Block { vec4 member; } block;\n"
                        "void main() { float uniformish = A + B[0].x + C.x + D.x + E.x; }\n");
    ASSERT_EQ(u.size(), 5u);
    EXPECT_EQ(u[0].name, "A");
    EXPECT_EQ(u[0].type, "float");
    EXPECT_EQ(u[1].name, "B");
    EXPECT_EQ(u[1].arraySize, 3);
    EXPECT_EQ(u[2].name, "C");
    EXPECT_EQ(u[2].type, "vec2");
    EXPECT_EQ(u[2].arraySize, 0);
    EXPECT_EQ(u[3].name, "D");
    EXPECT_EQ(u[4].name, "E");
    EXPECT_EQ(find(u, "member"), nullptr);
    // The position maps back to the file: B is at line 2, column 14.
    const SourceLocation b = source.locate(u[1].line, u[1].column);
    EXPECT_EQ(b.line, 2);
    EXPECT_EQ(b.column, 14);
}

TEST_F(UniformScanFileTest, BranchesFollowTheDefines) {
    const std::string text = "#ifdef BLOOM\n"
                             "uniform float Bloom;\n"
                             "#elif TAPS > 2\n"
                             "uniform float Wide;\n"
                             "#else\n"
                             "uniform float Narrow;\n"
                             "#endif\n"
                             "#ifndef BLOOM\n"
                             "uniform vec2 Kernel[TAPS];\n"
                             "#endif\n"
                             "void main() { }\n";
    auto u = scan(text, {{"BLOOM", "1"}, {"TAPS", "4"}});
    ASSERT_EQ(u.size(), 1u);
    EXPECT_EQ(u[0].name, "Bloom");
    u = scan(text, {{"TAPS", "4"}});
    ASSERT_EQ(u.size(), 2u);
    EXPECT_EQ(u[0].name, "Wide");
    EXPECT_EQ(u[1].name, "Kernel");
    EXPECT_EQ(u[1].arraySize, 4);
    u = scan(text, {{"TAPS", "2"}});
    ASSERT_EQ(u.size(), 2u);
    EXPECT_EQ(u[0].name, "Narrow");
}

TEST_F(UniformScanFileTest, DefinesInTheCodeAndNestedGroupsCount) {
    const auto u = scan("#define N 3\n"
                        "#if 0\n"
                        "  #if 1\n"
                        "  uniform float Never;\n"
                        "  #endif\n"
                        "#else\n"
                        "uniform float W[N];\n"
                        "#endif\n"
                        "#undef N\n"
                        "#ifdef N\n"
                        "uniform float Gone;\n"
                        "#endif\n");
    ASSERT_EQ(u.size(), 1u);
    EXPECT_EQ(u[0].name, "W");
    EXPECT_EQ(u[0].arraySize, 3);
    EXPECT_TRUE(u[0].certain);
}

TEST_F(UniformScanFileTest, AnUnevaluatedConditionMakesItsBranchesUncertain) {
    const auto u = scan("#define F(x) x\n"
                        "#if F(1)\n"
                        "uniform float Maybe;\n"
                        "#else\n"
                        "uniform float MaybeToo;\n"
                        "#endif\n"
                        "uniform float Sure;\n");
    ASSERT_EQ(u.size(), 3u);
    EXPECT_FALSE(u[0].certain);
    EXPECT_FALSE(u[1].certain);
    EXPECT_TRUE(u[2].certain);
}

TEST_F(UniformScanFileTest, CommentsLocalsAndUseAreTold) {
    const auto u = scan("// uniform float InComment;\n"
                        "/* uniform float InBlock;\n"
                        "   still */ uniform float After;\n"
                        "uniform float Unread;\n"
                        "void main() { float x = After; { uniform float notGlobal; } }\n");
    ASSERT_EQ(u.size(), 2u);
    EXPECT_EQ(u[0].name, "After");
    EXPECT_TRUE(u[0].used);
    EXPECT_EQ(u[1].name, "Unread");
    EXPECT_FALSE(u[1].used);
    EXPECT_EQ(source.locate(u[0].line, u[0].column).column, 27); // columns survive the blanked comment
}

} // namespace
