// The text half of pass fusion (shader/PassFusion.h): which shaders may run on the previous pass's value, the
// file-scope names a fused program renames, and the fused source itself. The GL half (the fused program's
// results against the passes run one by one) is tests/gl/FusionGLTest.cpp.
#include "shader/PassFusion.h"

#include "TestSupport.h"
#include "format/SearchPaths.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::shader;

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_TRUE(in.good() || in.eof()) << p;
    EXPECT_FALSE(ss.str().empty()) << p;
    return ss.str();
}

bool has(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) {
        ++n;
    }
    return n;
}

TEST(PassFusionTest, StripCommentsKeepsLines) {
    const std::string text = "a // x\nb /* y\n z */ c\nd/**/e\n";
    EXPECT_EQ(stripComments(text), "a  \nb  \n c\nd e\n");
    // A long comment leaves no long run of spaces behind (std::regex recurses per character of a run).
    EXPECT_EQ(stripComments("/*" + std::string(100000, '*') + "*/x"), " x");
}

TEST(PassFusionTest, FileScopeNamesFindsEveryKindOfDeclaration) {
    const std::string text = R"(#include "common/postprocess.glsl"
#define LOCAL_MACRO 3
uniform sampler2D SourceColor;
in vec2 vTexCoord;
flat in vec2 vSourcePixel;
uniform vec4 TintColor[3];
uniform float A, B;
layout(location = 1) uniform vec2 Placed;
const float kBig = 3.0e38, kSmall = min(1.0, 2.0);
struct Band { vec3 lo; vec3 hi; };
vec3 band(float i);
vec3 band(float i) {
    float local = i;
    return vec3(local);
}
void main() {
    vec4 inside = vec4(0.0);
}
)";
    const std::vector<std::string> names = fileScopeNames(stripComments(text));
    for (const char* n :
         {"SourceColor", "TintColor", "A", "B", "Placed", "kBig", "kSmall", "Band", "band", "main"}) {
        EXPECT_TRUE(has(names, n)) << n;
    }
    for (const char* n : {"local", "inside", "lo", "hi", "i", "LOCAL_MACRO", "vec3", "uniform", "layout",
                          "min", "vTexCoord", "vSourcePixel"}) {
        EXPECT_FALSE(has(names, n)) << n;
    }
}

TEST(PassFusionTest, PerPixelReadsAreRecognisedAndNothingElse) {
    const FusionTraits direct = analyseFusion(
        "uniform sampler2D SourceColor;\nvoid main() { fragColor = texture(SourceColor, vTexCoord); }\n");
    EXPECT_TRUE(direct.fusable);
    EXPECT_TRUE(direct.perPixelSource) << direct.reason;
    const FusionTraits fetch = analyseFusion("uniform sampler2D SourceColor;\nvoid main() { fragColor = "
                                             "texelFetch(SourceColor, ivec2(gl_FragCoord.xy), 0); }\n");
    EXPECT_TRUE(fetch.perPixelSource) << fetch.reason;
    const FusionTraits helper = analyseFusion(
        "uniform sampler2D SourceColor;\nuniform vec2 TargetDimension;\nvoid main() {\n  fragColor = "
        "ppfx_texelAtPixel( SourceColor ,\n vTexCoord, TargetDimension);\n}\n");
    EXPECT_TRUE(helper.perPixelSource) << helper.reason;

    // A neighbour, an offset, a size query or the sampler handed to a function: not this pixel.
    for (const char* body : {"texture(SourceColor, vTexCoord + vec2(0.01))",
                             "texelFetch(SourceColor, ivec2(gl_FragCoord.xy) + ivec2(1, 0), 0)",
                             "vec4(textureSize(SourceColor, 0), 0.0, 1.0)", "blur_sample(SourceColor)"}) {
        const FusionTraits t = analyseFusion(
            std::string("uniform sampler2D SourceColor;\nvoid main() { fragColor = ") + body + "; }\n");
        EXPECT_TRUE(t.fusable) << body;
        EXPECT_FALSE(t.perPixelSource) << body;
        EXPECT_NE(t.reason.find("away from its own pixel"), std::string::npos) << t.reason;
    }
    // A read in a comment does not count; the use in code does.
    const FusionTraits commented = analyseFusion("uniform sampler2D SourceColor;\n// texture(SourceColor, "
                                                 "vTexCoord + 1.0)\nvoid main() { fragColor = "
                                                 "texture(SourceColor, vTexCoord); }\n");
    EXPECT_TRUE(commented.perPixelSource) << commented.reason;
}

TEST(PassFusionTest, DiscardSeveralOutputsAndVSourcePixelAreRefused) {
    const FusionTraits d =
        analyseFusion("void main() { if (texture(SourceColor, vTexCoord).a < 0.5) discard; }\n");
    EXPECT_FALSE(d.fusable);
    EXPECT_NE(d.reason.find("discard"), std::string::npos);
    const FusionTraits two = analyseFusion("out vec4 a;\nout vec4 b;\nvoid main() { a = b = vec4(1.0); }\n");
    EXPECT_FALSE(two.fusable);
    const FusionTraits own =
        analyseFusion("layout(location = 0) out vec4 result;\nuniform sampler2D "
                      "SourceColor;\nvoid main() { result = texture(SourceColor, vTexCoord); }\n");
    EXPECT_TRUE(own.fusable) << own.reason;
    EXPECT_TRUE(own.perPixelSource) << own.reason;
    const FusionTraits rect = analyseFusion(
        "uniform sampler2D SourceColor;\nvoid main() { fragColor = texture(SourceColor, vTexCoord) * "
        "vSourcePixel.x; }\n");
    EXPECT_TRUE(rect.fusable);
    EXPECT_FALSE(rect.perPixelSource);
}

TEST(PassFusionTest, ReplacePixelReadsKeepsTheLineCount) {
    std::string plain = "a = texture(SourceColor,\n  vTexCoord);\nb = texture(SourceColor, vTexCoord);\n";
    EXPECT_EQ(replacePixelReads(plain, "v"), 2);
    EXPECT_EQ(plain, "a = v\n;\nb = v;\n");
}

// The shipped colour effects that only recolour a pixel fuse; the filters that sample around it do not.
TEST(PassFusionTest, ShippedShadersAreClassifiedByWhatTheySample) {
    const fs::path dir = ppfx::test::sourceDir() / "shaders" / "postprocess";
    for (const char* name : {"ColorInverse", "ColorSepia", "ColorMonochrome", "ColorBlackAndWhite",
                             "ColorBleach", "ColorBrighten", "ColorClipper", "ColorFilter", "ColorPosterize",
                             "ColorSepia2", "ColorThermal", "ColorCrazyColors", "ColorLayer"}) {
        const FusionTraits t = analyseFusion(readText(dir / (std::string(name) + ".frag")));
        EXPECT_TRUE(t.fusable && t.perPixelSource) << name << ": " << t.reason;
    }
    for (const char* name : {"ColorBlur", "ColorEdgeDetect", "ColorSharpen", "ColorDown4", "ColorOldFilm",
                             "ColorToneMap", "ColorCombineAdd", "ColorBrightPass"}) {
        const FusionTraits t = analyseFusion(readText(dir / (std::string(name) + ".frag")));
        EXPECT_FALSE(t.perPixelSource) << name;
    }
}

TEST(PassFusionTest, FusedSourceRenamesEachStageAndRunsThemInOrder) {
    const fs::path dir = ppfx::test::sourceDir() / "shaders" / "postprocess";
    const format::SearchPaths paths = format::SearchPaths::forDataDir(ppfx::test::sourceDir().string());
    std::vector<FusionStage> stages(3);
    stages[0].fragmentPath = (dir / "ColorBlur.frag").string(); // a filter may lead: it reads its target
    stages[0].store = StageStore::Unorm8Rgb;
    stages[1].fragmentPath = (dir / "ColorSepia.frag").string();
    stages[1].store = StageStore::Half;
    stages[2].fragmentPath = (dir / "ColorSepia.frag").string();
    Diagnostics diags;
    std::optional<ShaderSource> s = buildFusedShader(stages, paths, diags);
    ASSERT_TRUE(s) << ppfx::formatDiagnostics(diags);
    EXPECT_EQ(s->wrappedOutput, "fragColor");
    // Every stage's main and EffectWeight under its own prefix; one real main calling them in order.
    for (int k = 0; k < 3; ++k) {
        const std::string p = fusedPrefix(static_cast<std::size_t>(k));
        EXPECT_EQ(count(s->code, "#define main " + p + "main"), 1) << k;
        EXPECT_EQ(count(s->code, "#define SourceColor " + p + "SourceColor"), 1) << k;
        EXPECT_EQ(count(s->code, "#define EffectWeight " + p + "EffectWeight"), k == 0 ? 0 : 1) << k;
    }
    // The stages' mains are renamed by their #define; the last "void main()", the generated one, is the real
    // one.
    EXPECT_EQ(count(s->code, "#undef main"), 3);
    const std::size_t mainAt = s->code.rfind("void main()");
    ASSERT_NE(mainAt, std::string::npos);
    EXPECT_GT(mainAt, s->code.rfind("#undef main"));
    const std::string body = s->code.substr(mainAt);
    EXPECT_LT(body.find("ppfx_f0_main()"), body.find("ppfx_f1_main()"));
    EXPECT_LT(body.find("ppfx_f1_main()"), body.find("ppfx_f2_main()"));
    EXPECT_NE(body.find("ppfx_applyOutputRule(fragColor)"), std::string::npos);
    // The intermediate values stored as their targets would: 8-bit RGB after the blur, half after sepia 1.
    EXPECT_NE(body.find(", 3);"), std::string::npos);
    EXPECT_NE(body.find(", 1);"), std::string::npos);
    // The sepia stages read the value before them, not a texture; the blur still samples its SourceColor.
    EXPECT_EQ(count(s->code, "texture(SourceColor, vTexCoord)"), 0);
    EXPECT_GE(count(s->code, "ppfx_fusedSource;"), 2);
    // common/postprocess.glsl (#pragma once) appears once although every stage includes it.
    EXPECT_EQ(count(s->code, "vec3 ppfx_blend(vec3 a, vec3 b, float w)"), 1);
}

TEST(PassFusionTest, AStageThatIsNotPerPixelIsRefusedAfterTheFirst) {
    const fs::path dir = ppfx::test::sourceDir() / "shaders" / "postprocess";
    const format::SearchPaths paths = format::SearchPaths::forDataDir(ppfx::test::sourceDir().string());
    std::vector<FusionStage> stages(2);
    stages[0].fragmentPath = (dir / "ColorSepia.frag").string();
    stages[1].fragmentPath = (dir / "ColorBlur.frag").string();
    Diagnostics diags;
    EXPECT_FALSE(buildFusedShader(stages, paths, diags));
    ASSERT_EQ(diags.all().size(), 1u);
    EXPECT_EQ(diags.all()[0].code, "PPS012");
    EXPECT_NE(diags.all()[0].message.find("away from its own pixel"), std::string::npos);
}

} // namespace

namespace {

// Inputs the fuzzer taught us (tests/fuzz): std::regex recursed once per character of these runs and overflowed
// the stack. They must be analysed (and refused or not) without crashing.
TEST(PassFusionTest, LongRunsAndUnclosedLayoutsDoNotOverflowTheStack) {
    const std::string layout = "layout(" + std::string(200000, 'x') + ";";
    EXPECT_TRUE(fileScopeNames(layout).empty());
    const std::string spaces = "uniform" + std::string(200000, ' ') + "sampler2D SourceColor;\nvoid main() {}\n";
    const FusionTraits t = analyseFusion(spaces);
    EXPECT_FALSE(t.fusable);
    EXPECT_NE(t.reason.find("blank characters"), std::string::npos);
    EXPECT_EQ(vec4Outputs("out" + std::string(200000, ' ') + "vec4 x;"), std::vector<std::string>{"x"});
    EXPECT_EQ(vec4Outputs("out" + std::string(200000, '\n') + "vec4 y;"), std::vector<std::string>{"y"});
}

} // namespace
