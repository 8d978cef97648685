// The scanner behind the shader code's pattern scans (shader/GlslScanner.h), and the scans written with it:
// word boundaries, blanks and comments between tokens, unclosed constructs, and inputs of a megabyte that the
// regular expressions they replaced could not take (std::regex recursed once per character of a run).
#include "shader/GlslScanner.h"

#include "TestSupport.h"
#include "format/SearchPaths.h"
#include "shader/PassFusion.h"
#include "shader/ShaderSource.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <gtest/gtest.h>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace ppfx::shader;

constexpr std::string_view kQualifiers[] = {"flat", "smooth"};
constexpr std::size_t kMegabyte = 1 << 20;

std::string repeat(const std::string& unit, std::size_t size = kMegabyte) {
    std::string s;
    s.reserve(size + unit.size());
    while (s.size() < size) {
        s += unit;
    }
    return s;
}

double secondsFor(const std::function<void()>& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The times are printed, not asserted (a slow machine or a sanitizer must not fail a test): std::regex's
// failure on these inputs was a stack overflow, a crash; a quadratic scan of a megabyte would take many
// minutes and end at the test's timeout.
void printMeasured(const char* what, const std::vector<double>& seconds) {
    double most = 0.0;
    double total = 0.0;
    for (double t : seconds) {
        most = std::max(most, t);
        total += t;
    }
    std::printf("[ measured ] %s: %zu inputs, %.3f s in all, %.3f s at most\n", what, seconds.size(), total,
                most);
}

TEST(GlslScannerTest, AWordIsTheWholeRunOfWordCharacters) {
    for (const char* text : {"in", "in ", "in(", "in;"}) {
        GlslScanner s(text);
        EXPECT_TRUE(s.word("in")) << text;
        EXPECT_EQ(s.pos(), 2u) << text;
    }
    for (const char* text : {"int", "in_", "in2", "i", ""}) {
        GlslScanner s(text);
        EXPECT_FALSE(s.word("in")) << text;
        EXPECT_EQ(s.pos(), 0u) << text;
    }
    // A number is a word as \w saw it; an identifier does not start with a digit.
    GlslScanner n("2in x");
    EXPECT_EQ(n.identifier(), "");
    EXPECT_EQ(n.anyWord(), "2in");
    EXPECT_TRUE(n.blanks());
    EXPECT_EQ(n.identifier(), "x");
    EXPECT_TRUE(n.atEnd());

    EXPECT_TRUE(hasWord("a.in;", "in"));
    EXPECT_TRUE(hasWord("in", "in"));
    EXPECT_FALSE(hasWord("int x; 2in; in_; _in", "in"));
    // Bytes outside ASCII are not word characters (the C locale of the expressions replaced).
    EXPECT_TRUE(hasWord("\xc3\xa9in\xc3\xa9", "in"));
}

TEST(GlslScannerTest, MatchesStartOnlyAtWordStartsLeftmostFirst) {
    const GlslPattern call = [](GlslScanner& s) { return s.tokens({"f", "(", ")"}); };
    std::vector<std::size_t> begins;
    forEachMatch("f() xf() 1f() _f() f ( ) f()f()", call,
                 [&](std::size_t b, std::size_t) { begins.push_back(b); });
    EXPECT_EQ(begins, (std::vector<std::size_t>{0, 19, 25, 28}));

    std::string text = "a f() b f( \n ) c";
    EXPECT_EQ(replaceMatches(text, call, [](std::string_view m) { return "[" + std::string(m) + "]"; }), 2);
    EXPECT_EQ(text, "a [f()] b [f( \n )] c");
    std::string none = "g()";
    EXPECT_EQ(replaceMatches(none, call, [](std::string_view) { return std::string("x"); }), 0);
    EXPECT_EQ(none, "g()");
}

TEST(GlslScannerTest, AStepThatDoesNotMatchLeavesThePosition) {
    GlslScanner s("texture(SourceColor, vTexCoord");
    EXPECT_FALSE(s.tokens({"texture", "(", "SourceColor", ",", "vTexCoord", ")"}));
    EXPECT_EQ(s.pos(), 0u);
    EXPECT_FALSE(s.past(')'));
    EXPECT_EQ(s.pos(), 0u);
    EXPECT_FALSE(s.blanks());
    EXPECT_FALSE(s.punct('x'));
    EXPECT_EQ(s.pos(), 0u);
}

// The remembered answers of past() and skipWordsWithBlanks() hold from any start, in any order.
TEST(GlslScannerTest, RememberedAnswersHoldFromAnyStart) {
    GlslScanner s("a ( b ) c ) d");
    s.seek(2);
    ASSERT_TRUE(s.past(')'));
    EXPECT_EQ(s.pos(), 7u);
    s.seek(0);
    ASSERT_TRUE(s.past(')'));
    EXPECT_EQ(s.pos(), 7u);
    s.seek(7);
    ASSERT_TRUE(s.past(')'));
    EXPECT_EQ(s.pos(), 11u);
    s.seek(4);
    ASSERT_TRUE(s.past(')'));
    EXPECT_EQ(s.pos(), 7u);
    s.seek(11);
    EXPECT_FALSE(s.past(')'));
    EXPECT_EQ(s.pos(), 11u);

    GlslScanner q("flat smooth flat in flatx flat");
    q.skipWordsWithBlanks(kQualifiers);
    EXPECT_EQ(q.pos(), 17u);
    q.seek(5); // inside the run: same end
    q.skipWordsWithBlanks(kQualifiers);
    EXPECT_EQ(q.pos(), 17u);
    q.seek(6); // inside a word: not a start, nothing to skip
    q.skipWordsWithBlanks(kQualifiers);
    EXPECT_EQ(q.pos(), 6u);
    q.seek(20); // "flatx" is not flat; the last flat has no blank after it
    q.skipWordsWithBlanks(kQualifiers);
    EXPECT_EQ(q.pos(), 20u);
    q.seek(26);
    q.skipWordsWithBlanks(kQualifiers);
    EXPECT_EQ(q.pos(), 26u);
}

TEST(GlslScannerTest, BlanksAndCommentsBetweenTokens) {
    std::string plain = stripComments("a = texture /* x */ ( SourceColor,// y\n\tvTexCoord\r\n) ;");
    EXPECT_EQ(replacePixelReads(plain, "v"), 1);
    EXPECT_EQ(plain, "a = v\n\n ;");
    std::string fetch = "texelFetch(SourceColor,ivec2(gl_FragCoord . xy),0) texelFetch(SourceColor, "
                        "ivec2(gl_FragCoord.xyz), 0) texelFetch(SourceColor, ivec2(gl_FragCoord.xy), 0u)";
    EXPECT_EQ(replacePixelReads(fetch, "v"), 1);
    EXPECT_EQ(fetch.substr(0, 2), "v ");

    EXPECT_EQ(vec4Outputs("layout(location = 0) out /* c */ highp\n vec4 // d\n color ;"),
              std::vector<std::string>{"color"});
    EXPECT_EQ(vec4Outputs("out flat smooth vec4 a; out vec4 b;out vec4 a;"),
              (std::vector<std::string>{"a", "b"}));
    EXPECT_TRUE(vec4Outputs("outx vec4 a; out vec4x b; out vec4 2c; void f() { out vec4 d; }").empty());
}

TEST(GlslScannerTest, UnclosedConstructs) {
    EXPECT_TRUE(vec4Outputs("out vec4 x").empty());
    EXPECT_TRUE(vec4Outputs("/* out vec4 x;").empty());
    EXPECT_TRUE(vec4Outputs("{ out vec4 x;").empty());
    EXPECT_EQ(vec4Outputs("// out vec4 x;"), std::vector<std::string>{});
    EXPECT_EQ(stripComments("a /* b\nc"), "a  \n");
    std::string plain = "texture(SourceColor, vTexCoord";
    EXPECT_EQ(replacePixelReads(plain, "v"), 0);
    // An unclosed layout( takes the rest of its declaration out of the names; the analysis still sees the
    // sampler's declaration after it.
    EXPECT_TRUE(fileScopeNames("layout(location = 0 uniform float A;").empty());
    const FusionTraits t = analyseFusion("layout(std140 uniform sampler2D SourceColor;\nvoid main() {}\n");
    EXPECT_TRUE(t.fusable) << t.reason;
}

// A megabyte of what made std::regex recurse or what would make a scan from every word start quadratic:
// every scan finishes, without recursion, with the right answer.
TEST(GlslScannerTest, MegabyteAdversarialInputsAreScannedWithoutRecursion) {
    const std::size_t mb = kMegabyte;
    const std::vector<std::string> inputs = {
        std::string(mb, ' '),
        std::string(mb, '('),
        std::string(mb, '\n'),
        std::string(mb, 'x'),
        repeat("layout("),
        repeat("flat "),
        repeat("in "),
        repeat("out "),
        repeat("out flat "),
        repeat("texture ( "),
        repeat("texture(SourceColor, vTexCoord)"),
        repeat("uniform "),
        repeat("float a; "),
        repeat("out vec4 a; "),
        "out" + std::string(mb, ' ') + "vec4 x;",
    };
    std::vector<double> seconds;
    for (const std::string& text : inputs) {
        seconds.push_back(secondsFor([&] {
            (void)analyseFusion(text);
            (void)vec4Outputs(text);
            std::string plain = stripComments(text);
            (void)fileScopeNames(plain);
            (void)replacePixelReads(plain, "v");
        }));
    }
    printMeasured("megabyte scans", seconds);
    EXPECT_EQ(vec4Outputs("out" + std::string(mb, ' ') + "vec4 x;"), std::vector<std::string>{"x"});
    std::string reads = repeat("texture(SourceColor, vTexCoord)");
    const int expected = static_cast<int>(reads.size() / 31); // before the replacement shortens it
    EXPECT_EQ(replacePixelReads(reads, "v"), expected);
    EXPECT_EQ(reads, std::string(static_cast<std::size_t>(expected), 'v'));
}

// The builder's scans of a stage (the contract's input declarations, the stage's own output) on stages where
// many starts lead to one place: many "layout(" before one ')', a long run of qualifiers without an "in".
TEST(GlslScannerTest, FusedBuildOfAdversarialStagesFinishesWithTheRightVerdict) {
    const std::filesystem::path dir = ppfx::test::scratchDir("glsl-scanner-fusion");
    const ppfx::format::SearchPaths paths =
        ppfx::format::SearchPaths::forDataDir(ppfx::test::sourceDir().string());
    const std::string body = "\nvoid main() { fragColor = vec4(1.0); }\n";
    const std::vector<std::string> stages = {
        repeat("layout(") + ") " + repeat("flat ") + "in x;" + body,
        repeat("flat ") + "in vec2 x;" + body,
        repeat("layout(") + ") out highp highp vec4 r; out vec4 r;\nvoid main() { r = vec4(1.0); }\n",
        repeat("layout(x) flat ") + "in vec2 vTexCoord;" + body,
    };
    std::vector<double> seconds;
    for (std::size_t i = 0; i < stages.size(); ++i) {
        const std::string path =
            ppfx::test::writeFile(dir / ("stage" + std::to_string(i) + ".frag"), stages[i]);
        std::vector<FusionStage> fused(2);
        fused[0].fragmentPath = path;
        fused[1].fragmentPath =
            (ppfx::test::sourceDir() / "shaders" / "postprocess" / "ColorSepia.frag").string();
        ppfx::Diagnostics diags;
        std::optional<ShaderSource> s;
        seconds.push_back(secondsFor([&] { s = buildFusedShader(fused, paths, diags); }));
        // The third keeps "out highp highp vec4 r;" (one precision is all a declaration may have) as a
        // second output beside the shared one: refused, in time.
        EXPECT_EQ(s.has_value(), i != 2) << i << ": " << ppfx::formatDiagnostics(diags);
    }
    printMeasured("fused builds", seconds);
}

} // namespace
