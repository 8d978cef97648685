// The output rule without a GPU: which steps the plan clamps and dithers, how the preprocessor wraps a pass's
// main with the runtime's epilogue (and when it cannot), and the statistics of the CPU dither offsets.
#include "TestSupport.h"
#include "base/Diagnostic.h"
#include "image/Dither.h"
#include "plan/ChainPlan.h"
#include "runtime/ChainLoader.h"
#include "shader/ShaderSource.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace ppfx;
using format::TextureFormat;

runtime::LoadedChain chainOf(const std::vector<TextureFormat>& formats) {
    runtime::LoadedChain c;
    for (std::size_t i = 0; i < formats.size(); ++i) {
        runtime::LoadedPass p;
        p.format = formats[i];
        p.def.materialRef = "P" + std::to_string(i) + ".mat";
        c.passes.push_back(p);
    }
    return c;
}

plan::ChainPlan mustPlan(const runtime::LoadedChain& c, image::Encoding enc, const plan::PlanOptions& o) {
    Diagnostics diags;
    std::optional<plan::ChainPlan> p = plan::planChain(c, 8, 4, enc, o, diags);
    EXPECT_TRUE(p.has_value()) << formatDiagnostics(diags);
    return p.value_or(plan::ChainPlan{});
}

TEST(OutputRuleTest, FloatTargetsClampToTheirLargestFiniteValueAndEightBitTargetsDither) {
    // 8-bit, half, float passes; a float input (ingest to sRGB 8-bit), an 8-bit sRGB PNG output (egress).
    const runtime::LoadedChain c =
        chainOf({TextureFormat::R8G8B8, TextureFormat::R16G16B16A16F, TextureFormat::R32G32B32A32F});
    plan::PlanOptions o;
    o.outputType = image::PixelType::U8;
    const plan::ChainPlan p = mustPlan(c, image::Encoding::Linear, o);
    int passes = 0;
    bool sawEgress = false;
    for (const plan::Step& s : p.steps) {
        if (s.kind == plan::StepKind::Pass) {
            const TextureFormat f = c.passes[static_cast<std::size_t>(s.pass)].format;
            ++passes;
            if (f == TextureFormat::R8G8B8) {
                EXPECT_EQ(s.outputLimit, 0.0);
                EXPECT_EQ(s.ditherAmplitude, plan::kDitherAmplitude);
            } else if (f == TextureFormat::R16G16B16A16F) {
                EXPECT_EQ(s.outputLimit, 65504.0);
                EXPECT_EQ(s.ditherAmplitude, 0.0);
            } else {
                EXPECT_EQ(s.outputLimit, static_cast<double>(std::numeric_limits<float>::max()));
                EXPECT_EQ(s.ditherAmplitude, 0.0);
            }
        }
        if (s.kind == plan::StepKind::Egress) {
            sawEgress = true;
            EXPECT_EQ(s.targetType, plan::TargetType::U8);
            EXPECT_EQ(s.ditherAmplitude, plan::kDitherAmplitude); // the output file's quantization
            EXPECT_EQ(s.outputLimit, 0.0);
        }
    }
    EXPECT_EQ(passes, 3);
    EXPECT_TRUE(sawEgress);
    // Dither keeps the stored value within one step of the exact one: rounding (0.5) + half the amplitude.
    EXPECT_LT(0.5 + plan::kDitherAmplitude / 2.0, 1.0);
}

TEST(OutputRuleTest, DitherCanBeSwitchedOffAndHalfEgressClamps) {
    const runtime::LoadedChain c = chainOf({TextureFormat::R8G8B8A8, TextureFormat::R32G32B32A32F});
    plan::PlanOptions o;
    o.dither = false;
    o.outputType = image::PixelType::F16;
    o.outputSpace = plan::Space::Srgb; // a float chain's linear result to sRGB half: an egress step
    const plan::ChainPlan p = mustPlan(c, image::Encoding::Srgb, o);
    bool sawEgress = false;
    for (const plan::Step& s : p.steps) {
        EXPECT_EQ(s.ditherAmplitude, 0.0) << plan::stepKindName(s.kind);
        if (s.kind == plan::StepKind::Egress) {
            sawEgress = true;
            EXPECT_EQ(s.outputLimit, 65504.0);
        }
    }
    EXPECT_TRUE(sawEgress);
    plan::Step u16;
    u16.targetType = plan::TargetType::U16;
    EXPECT_EQ(plan::targetFiniteLimit(u16), 0.0);
    EXPECT_FALSE(plan::targetIsEightBit(u16));
}

TEST(OutputRuleTest, Vec4OutputsAreFoundAtGlobalScopeOnly) {
    EXPECT_EQ(shader::vec4Outputs("out vec4 fragColor;\nvoid main() { fragColor = vec4(1); }\n"),
              (std::vector<std::string>{"fragColor"}));
    EXPECT_EQ(shader::vec4Outputs("layout(location = 0) out highp vec4 colour ;\n"),
              (std::vector<std::string>{"colour"}));
    // Comments, other types, inputs and a struct member named alike are not outputs.
    EXPECT_TRUE(shader::vec4Outputs("// out vec4 a;\n/* out vec4 b; */\nin vec4 c;\nout vec2 d;\n"
                                    "struct S { vec4 e; };\n")
                    .empty());
    EXPECT_EQ(shader::vec4Outputs("layout(location=0) out vec4 a;\nlayout(location=1) out vec4 b;\n"),
              (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(shader::vec4Outputs("out vec4 a;\n#ifdef X\nout vec4 a;\n#endif\n"),
              (std::vector<std::string>{"a"}));
}

class EpilogueTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = test::scratchDir(std::string("epilogue-") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        paths.shaderRoots = {(test::sourceDir() / "shaders").string()};
    }
    std::optional<shader::ShaderSource> wrap(const std::string& text) {
        const std::string path = test::writeFile(dir / "pass.frag", text).string();
        return shader::preprocessShader(path, shader::Stage::Fragment, {}, paths, diags, {},
                                        "common/epilogue.glsl");
    }
    std::filesystem::path dir;
    format::SearchPaths paths;
    Diagnostics diags;
};

TEST_F(EpilogueTest, ThePassMainIsRenamedAndTheEpilogueCallsIt) {
    auto s = wrap("#version 450 core\nout vec4 colour;\nvoid main() { colour = vec4(2.0); }\n");
    ASSERT_TRUE(s) << formatDiagnostics(diags);
    EXPECT_EQ(s->wrappedOutput, "colour");
    const std::string& code = s->code;
    const std::size_t rename = code.find("#define main ppfx_pass_main\n");
    const std::size_t passMain = code.find("void main() { colour");
    const std::size_t undef = code.find("#undef main\n#define PPFX_OUTPUT colour\n");
    const std::size_t realMain = code.find("ppfx_pass_main();");
    ASSERT_NE(rename, std::string::npos) << code;
    ASSERT_NE(undef, std::string::npos) << code;
    ASSERT_NE(realMain, std::string::npos) << code;
    EXPECT_LT(rename, passMain);
    EXPECT_LT(passMain, undef);
    EXPECT_LT(undef, realMain);
    EXPECT_NE(code.find("ppfx_applyOutputRule(PPFX_OUTPUT)"), std::string::npos);
    // The appended files are in the line map after the pass's own file, so compiler logs name them.
    ASSERT_GE(s->files.size(), 3u);
    EXPECT_NE(s->files[1].find("epilogue.glsl"), std::string::npos);
}

TEST_F(EpilogueTest, AShaderWithoutExactlyOneVec4OutputIsLeftAlone) {
    for (const char* text : {"layout(location=0) out vec4 a;\nlayout(location=1) out vec4 b;\n"
                             "void main() { a = vec4(1); b = vec4(2); }\n",
                             "out vec3 rgb;\nvoid main() { rgb = vec3(1); }\n"}) {
        auto s = wrap(text);
        ASSERT_TRUE(s) << formatDiagnostics(diags);
        EXPECT_TRUE(s->wrappedOutput.empty());
        EXPECT_EQ(s->code.find("ppfx_pass_main"), std::string::npos) << s->code;
        EXPECT_EQ(s->files.size(), 1u);
    }
}

TEST_F(EpilogueTest, AnEpilogueNotInTheShaderRootsIsAnError) {
    paths.shaderRoots = {dir.string()};
    auto s = wrap("out vec4 fragColor;\nvoid main() { fragColor = vec4(1); }\n");
    EXPECT_FALSE(s);
    EXPECT_NE(formatDiagnostics(diags).find("PPS011"), std::string::npos) << formatDiagnostics(diags);
}

TEST(DitherTest, OffsetsAreUniformInHalfOpenUnitIntervalAndUncorrelatedAcrossSalts) {
    const int n = 256;
    double sum = 0;
    double sumSq = 0;
    double cross = 0;
    float lo = 1;
    float hi = -1;
    std::vector<int> histogram(8, 0);
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            const float a = image::ditherOffset(x, y, 0);
            const float b = image::ditherOffset(x, y, 1);
            lo = std::min(lo, a);
            hi = std::max(hi, a);
            sum += a;
            sumSq += static_cast<double>(a) * a;
            cross += static_cast<double>(a) * b;
            ++histogram[static_cast<std::size_t>(std::floor((a + 0.5f) * 8.0f))];
        }
    }
    const double count = static_cast<double>(n) * n;
    EXPECT_GE(lo, -0.5f);
    EXPECT_LT(hi, 0.5f);
    EXPECT_NEAR(sum / count, 0.0, 0.005);
    EXPECT_NEAR(sumSq / count, 1.0 / 12.0, 0.002); // the variance of a uniform on a unit interval
    EXPECT_NEAR(cross / count, 0.0, 0.002);        // consecutive steps do not repeat one pattern
    for (int h : histogram) {
        EXPECT_NEAR(h / count, 1.0 / 8.0, 0.01);
    }
    // Neighbours are not correlated either (no visible structure along rows).
    double lag = 0;
    for (int x = 0; x + 1 < n; ++x) {
        lag += static_cast<double>(image::ditherOffset(x, 7, 3)) * image::ditherOffset(x + 1, 7, 3);
    }
    EXPECT_NEAR(lag / (n - 1), 0.0, 0.01);
    EXPECT_EQ(image::ditherHash(0u), 0u);
    EXPECT_NE(image::ditherHash(1u), 1u);
}

} // namespace
