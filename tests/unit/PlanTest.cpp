// The plan stage, without a GPU: target sizes of scaled passes, ping-pong slot pooling by liveness, the
// colour space steps (Ingest, Convert, Egress) and the target size limit (PPR006).
#include "TestSupport.h"
#include "base/Diagnostic.h"
#include "classes/Builtins.h"
#include "plan/ChainPlan.h"
#include "runtime/ChainLoader.h"
#include "runtime/Registries.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::plan;
using format::TextureFormat;

runtime::LoadedPass makePass(TextureFormat f, double scaleX = 1.0, double scaleY = 1.0, int line = 0) {
    runtime::LoadedPass p;
    p.format = f;
    p.def.materialRef = "P" + std::to_string(line) + ".mat";
    p.def.location = SourceLocation{"chain.pp", line, 3};
    if (scaleX != 1.0) {
        p.params.setFloats("ScaleX", {scaleX});
    }
    if (scaleY != 1.0) {
        p.params.setFloats("fScaleY", {scaleY}); // the seed's spelling
    }
    return p;
}

runtime::LoadedChain chainOf(std::vector<runtime::LoadedPass> passes) {
    runtime::LoadedChain c;
    c.passes = std::move(passes);
    return c;
}

std::vector<StepKind> kinds(const ChainPlan& p) {
    std::vector<StepKind> out;
    for (const Step& s : p.steps) {
        out.push_back(s.kind);
    }
    return out;
}

ChainPlan mustPlan(const runtime::LoadedChain& c, int w, int h, image::Encoding enc = image::Encoding::Srgb,
                   const PlanOptions& opts = {}) {
    Diagnostics diags;
    std::optional<ChainPlan> p = planChain(c, w, h, enc, opts, diags);
    EXPECT_TRUE(p.has_value()) << formatDiagnostics(diags);
    EXPECT_FALSE(diags.hasErrors());
    return p.value_or(ChainPlan{});
}

TEST(PlanTest, ScaledSizeRules) {
    EXPECT_EQ(scaledSize(10, 0.5), 5);
    EXPECT_EQ(scaledSize(7, 0.5), 4); // ceil: the target covers its whole source
    EXPECT_EQ(scaledSize(7, 0.25), 2);
    EXPECT_EQ(scaledSize(1000, 1.0 / 3.0), 334);
    EXPECT_EQ(scaledSize(3840, 0.25), 960);
    EXPECT_EQ(scaledSize(2160, 0.25), 540);
    // Within 1e-6 of an integer snaps to it: 1/3 * 3 returns to the original size, 0.1 * 3 does not ceil up.
    EXPECT_EQ(scaledSize(1000, (1.0 / 3.0) * 3.0), 1000);
    EXPECT_EQ(scaledSize(10, 0.1 * 3.0), 3);
    EXPECT_EQ(scaledSize(10, 0.30000001), 3);
    EXPECT_EQ(scaledSize(999, (1.0 / 7.0) * 7.0), 999);
    // ... but not further away than that, whatever the size.
    EXPECT_EQ(scaledSize(10, 0.3000002), 4);
    EXPECT_EQ(scaledSize(20000, 0.50000001), 10001);
    EXPECT_EQ(scaledSize(16000, 1.000001), 16001);
    // At least 1x1.
    EXPECT_EQ(scaledSize(1, 0.25), 1);
    EXPECT_EQ(scaledSize(3, 0.01), 1);
    EXPECT_EQ(scaledSize(5, 0.0), 1);
    EXPECT_EQ(scaledSize(5, -2.0), 1);
    EXPECT_EQ(scaledSize(5, std::numeric_limits<double>::quiet_NaN()), 1);
    EXPECT_EQ(scaledSize(0, 1.0), 1);
    EXPECT_EQ(scaledSize(2000000000, 4.0), 2147483647);
}

TEST(PlanTest, PassScaleReadsBothSpellings) {
    runtime::ParameterBlock b;
    EXPECT_EQ(passScale(b, false), 1.0);
    EXPECT_EQ(passScale(b, true), 1.0);
    b.setFloats("fScaleX", {0.5});
    b.setFloats("fScaleY", {0.25});
    EXPECT_EQ(passScale(b, false), 0.5);
    EXPECT_EQ(passScale(b, true), 0.25);
    b.setFloats("ScaleX", {2.0}); // ScaleX wins over fScaleX
    EXPECT_EQ(passScale(b, false), 2.0);
    EXPECT_EQ(passScale(b, true), 0.25);
}

// The scale annotations come from real .mat files through the loader: down by 4, then up by 4.
TEST(PlanTest, QuarterThenFourReturnsToTheInputSize) {
    const fs::path dir = test::scratchDir("plan-quarter");
    test::writeFile(dir / "s.frag", "void main() {}\n");
    test::writeFile(dir / "Down.mat", "<Material Version=\"1\"><Shader Fragment=\"s.frag\"/>"
                                      "<Float Name=\"ScaleX\">0.25</Float><Float Name=\"ScaleY\">0.25</Float>"
                                      "</Material>");
    test::writeFile(dir / "Up.mat", "<Material Version=\"1\"><Shader Fragment=\"s.frag\"/>"
                                    "<Float Name=\"fScaleX\">4</Float><Float Name=\"fScaleY\">4</Float>"
                                    "</Material>");
    const std::string chainPath = test::writeFile(dir / "c.pp", "<PostProcess Version=\"1\">\n"
                                                                "  <Pass Material=\"Down.mat\"/>\n"
                                                                "  <Pass Material=\"Up.mat\"/>\n"
                                                                "</PostProcess>\n")
                                      .string();
    runtime::Registries reg;
    effects::registerBuiltins(reg);
    Diagnostics diags;
    std::optional<runtime::LoadedChain> chain = runtime::loadChains({chainPath}, {}, reg, {}, diags);
    ASSERT_TRUE(chain.has_value()) << formatDiagnostics(diags);

    const struct { int w, h, w0, h0; } cases[] = {{1, 1, 1, 1}, {7, 3, 2, 1}, {3840, 2160, 960, 540}};
    for (const auto& c : cases) {
        ChainPlan p = mustPlan(*chain, c.w, c.h);
        ASSERT_EQ(p.steps.size(), 2u) << c.w;
        EXPECT_EQ(p.steps[0].width, c.w0);
        EXPECT_EQ(p.steps[0].height, c.h0);
        EXPECT_EQ(p.steps[0].scaleX, 0.25);
        EXPECT_EQ(p.steps[1].width, c.w) << "cumulative: relative to the input, not to the previous target";
        EXPECT_EQ(p.steps[1].height, c.h);
        EXPECT_EQ(p.steps[1].scaleY, 4.0);
        EXPECT_EQ(p.outputWidth, c.w);
        EXPECT_EQ(p.outputHeight, c.h);
        EXPECT_EQ(p.outputStep, 1);
        EXPECT_EQ(p.slots.size(), 2u);
    }
}

TEST(PlanTest, ChainNotReturningToOneGivesTheFinalSize) {
    ChainPlan p = mustPlan(chainOf({makePass(TextureFormat::R8G8B8, 0.5, 0.5)}), 101, 50);
    EXPECT_EQ(p.outputWidth, 51);
    EXPECT_EQ(p.outputHeight, 25);
}

TEST(PlanTest, ThreeSameSizePassesPingPongBetweenTwoSlots) {
    runtime::LoadedChain c = chainOf(
        {makePass(TextureFormat::R8G8B8), makePass(TextureFormat::R8G8B8), makePass(TextureFormat::R8G8B8)});
    ChainPlan p = mustPlan(c, 640, 480);
    ASSERT_EQ(p.steps.size(), 3u);
    EXPECT_EQ(p.slots.size(), 2u);
    EXPECT_EQ(p.steps[0].slot, 0);
    EXPECT_EQ(p.steps[1].slot, 1);
    EXPECT_EQ(p.steps[2].slot, 0);
    EXPECT_EQ(p.steps[0].source, -1);
    EXPECT_EQ(p.steps[1].source, 0);
    EXPECT_EQ(p.steps[2].source, 1);
    EXPECT_EQ(p.steps[0].lastUse, 1);
    EXPECT_EQ(p.steps[2].lastUse, 3); // the readback
    for (const Slot& s : p.slots) {
        EXPECT_EQ(s.width, 640);
        EXPECT_EQ(s.height, 480);
        EXPECT_EQ(s.format, TextureFormat::R8G8B8);
    }
    EXPECT_EQ(p.targetBytes(), 2u * 640u * 480u * 4u);
}

TEST(PlanTest, SlotsArePooledBySize) {
    // W, W/2, W, W: the third reuses the first's slot, the fourth cannot (the third is still being read).
    runtime::LoadedChain c =
        chainOf({makePass(TextureFormat::R8G8B8A8), makePass(TextureFormat::R8G8B8A8, 0.5, 0.5),
                 makePass(TextureFormat::R8G8B8A8, 2.0, 2.0), makePass(TextureFormat::R8G8B8A8)});
    ChainPlan p = mustPlan(c, 64, 64);
    ASSERT_EQ(p.steps.size(), 4u);
    EXPECT_EQ(p.steps[1].width, 32);
    EXPECT_EQ(p.steps[2].width, 64);
    EXPECT_EQ(p.steps[0].slot, 0);
    EXPECT_EQ(p.steps[1].slot, 1);
    EXPECT_EQ(p.steps[2].slot, 0);
    EXPECT_EQ(p.steps[3].slot, 2);
    EXPECT_EQ(p.slots.size(), 3u);
    EXPECT_EQ(p.slots[1].width, 32);
}

TEST(PlanTest, LdrChainOnSrgbInputNeedsNoConversion) {
    runtime::LoadedChain c = chainOf({makePass(TextureFormat::R8G8B8), makePass(TextureFormat::R8G8B8A8)});
    ChainPlan p = mustPlan(c, 16, 8);
    EXPECT_EQ(p.inputSpace, Space::Srgb);
    EXPECT_EQ(kinds(p), (std::vector<StepKind>{StepKind::Pass, StepKind::Pass}));
    for (const Step& s : p.steps) {
        EXPECT_EQ(s.space, Space::Srgb);
        EXPECT_EQ(s.scene, -1); // SceneColor is the uploaded input itself
    }
    EXPECT_EQ(p.outputStep, 1);
}

TEST(PlanTest, FloatChainOnSrgbInputIngestsAndEgresses) {
    runtime::LoadedChain c =
        chainOf({makePass(TextureFormat::R16G16B16A16F), makePass(TextureFormat::R16G16B16A16F)});
    ChainPlan p = mustPlan(c, 16, 8);
    ASSERT_EQ(kinds(p),
              (std::vector<StepKind>{StepKind::Ingest, StepKind::Pass, StepKind::Pass, StepKind::Egress}));
    const Step& in = p.steps[0];
    EXPECT_EQ(in.fromSpace, Space::Srgb);
    EXPECT_EQ(in.space, Space::Linear);
    EXPECT_EQ(in.format, TextureFormat::R16G16B16A16F);
    EXPECT_EQ(in.width, 16);
    EXPECT_EQ(in.height, 8);
    EXPECT_EQ(p.steps[1].source, 0); // the ingested input is the first pass's source and every pass's scene
    EXPECT_EQ(p.steps[1].scene, 0);
    EXPECT_EQ(p.steps[2].source, 1);
    EXPECT_EQ(p.steps[2].scene, 0);
    EXPECT_EQ(p.steps[1].space, Space::Linear);
    const Step& eg = p.steps[3];
    EXPECT_EQ(eg.fromSpace, Space::Linear);
    EXPECT_EQ(eg.space, Space::Srgb);
    EXPECT_EQ(eg.targetType, TargetType::U8);
    EXPECT_EQ(eg.source, 2);
    EXPECT_EQ(p.outputStep, 3);
    EXPECT_EQ(p.steps[0].lastUse, 2); // the ingest lives as long as a pass reads its SceneColor
    // The ingest is still read by pass 2, so pass 2 cannot take its slot.
    EXPECT_NE(p.steps[2].slot, p.steps[0].slot);

    // A linear output file (EXR) needs no egress.
    PlanOptions exr;
    exr.outputSpace = Space::Linear;
    exr.outputType = image::PixelType::F16;
    ChainPlan q = mustPlan(c, 16, 8, image::Encoding::Srgb, exr);
    EXPECT_EQ(kinds(q), (std::vector<StepKind>{StepKind::Ingest, StepKind::Pass, StepKind::Pass}));
}

TEST(PlanTest, LinearInputToLdrChainIngestsToSrgb) {
    PlanOptions exr;
    exr.outputSpace = Space::Linear;
    exr.outputType = image::PixelType::F32;
    ChainPlan p = mustPlan(chainOf({makePass(TextureFormat::R8G8B8)}), 4, 4, image::Encoding::Linear, exr);
    EXPECT_EQ(p.inputSpace, Space::Linear);
    ASSERT_EQ(kinds(p), (std::vector<StepKind>{StepKind::Ingest, StepKind::Pass, StepKind::Egress}));
    EXPECT_EQ(p.steps[0].fromSpace, Space::Linear);
    EXPECT_EQ(p.steps[0].space, Space::Srgb);
    EXPECT_EQ(p.steps[2].targetType, TargetType::F32);
    EXPECT_EQ(p.steps[2].space, Space::Linear);
}

TEST(PlanTest, ChainsOfDifferentFormatsGetAConvertBetweenThem) {
    runtime::LoadedChain c =
        chainOf({makePass(TextureFormat::R8G8B8), makePass(TextureFormat::R32G32B32A32F, 0.5, 0.5)});
    ChainPlan p = mustPlan(c, 20, 10);
    ASSERT_EQ(kinds(p), (std::vector<StepKind>{StepKind::Ingest, StepKind::Pass, StepKind::Convert,
                                               StepKind::Pass, StepKind::Egress}));
    EXPECT_EQ(p.steps[1].source, -1);
    EXPECT_EQ(p.steps[1].scene, -1);
    const Step& cv = p.steps[2];
    EXPECT_EQ(cv.fromSpace, Space::Srgb);
    EXPECT_EQ(cv.space, Space::Linear);
    EXPECT_EQ(cv.source, 1);
    EXPECT_EQ(cv.format, TextureFormat::R32G32B32A32F);
    EXPECT_EQ(cv.width, 20); // the size of what it converts, not of the next pass's target
    EXPECT_EQ(p.steps[3].source, 2);
    EXPECT_EQ(p.steps[3].scene, 0);
    EXPECT_EQ(p.steps[3].width, 10);
    EXPECT_EQ(p.steps[4].width, 10);
    EXPECT_EQ(p.outputWidth, 10);

    // The other order: float first, then 8-bit; the 8-bit pass's SceneColor is the raw input, no egress.
    runtime::LoadedChain d =
        chainOf({makePass(TextureFormat::R16G16B16A16F), makePass(TextureFormat::R8G8B8)});
    ChainPlan q = mustPlan(d, 20, 10);
    ASSERT_EQ(kinds(q),
              (std::vector<StepKind>{StepKind::Ingest, StepKind::Pass, StepKind::Convert, StepKind::Pass}));
    EXPECT_EQ(q.steps[2].fromSpace, Space::Linear);
    EXPECT_EQ(q.steps[2].space, Space::Srgb);
    EXPECT_EQ(q.steps[3].scene, -1);
}

TEST(PlanTest, NoPassesCopiesTheInput) {
    ChainPlan p = mustPlan(chainOf({}), 5, 6);
    EXPECT_TRUE(p.steps.empty());
    EXPECT_EQ(p.outputStep, -1);
    EXPECT_EQ(p.outputWidth, 5);
    EXPECT_EQ(p.outputHeight, 6);
}

TEST(PlanTest, PPR006TargetAboveTheLimit) {
    runtime::LoadedChain c =
        chainOf({makePass(TextureFormat::R8G8B8, 1.0, 1.0, 2), makePass(TextureFormat::R8G8B8, 4.0, 1.0, 3)});
    Diagnostics diags;
    std::optional<ChainPlan> p = planChain(c, 5000, 10, image::Encoding::Srgb, PlanOptions{}, diags);
    EXPECT_FALSE(p.has_value());
    ASSERT_EQ(diags.all().size(), 1u) << formatDiagnostics(diags);
    const Diagnostic& d = diags.all()[0];
    EXPECT_EQ(d.code, "PPR006");
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.location.file, "chain.pp");
    EXPECT_EQ(d.location.line, 3);
    EXPECT_EQ(d.location.column, 3);
    EXPECT_NE(d.message.find("20000x10"), std::string::npos) << d.message;

    PlanOptions small;
    small.maxTargetSize = 100;
    Diagnostics d2;
    EXPECT_TRUE(
        planChain(chainOf({makePass(TextureFormat::R8G8B8)}), 100, 100, image::Encoding::Srgb, small, d2));
    EXPECT_FALSE(
        planChain(chainOf({makePass(TextureFormat::R8G8B8)}), 100, 101, image::Encoding::Srgb, small, d2));
    EXPECT_TRUE(d2.has("PPR006"));
}

} // namespace

// Fusion and leaving out (docs/performance.md): the plan merges a per-pixel pass into the step of the pass it
// reads when size, format and scale agree, keeps each value's dither salt, and drops passes nothing reads.
namespace fusion {

using namespace ppfx;
using namespace ppfx::plan;
using format::TextureFormat;

PassSampling perPixel(int units = 0) {
    PassSampling s;
    s.fusable = true;
    s.perPixelSource = true;
    s.textureUnits = units;
    return s;
}

PassSampling filter() { // may lead a fused step, not follow one
    PassSampling s;
    s.fusable = true;
    return s;
}

TEST(PlanTest, ConsecutivePerPixelPassesShareOneStep) {
    const auto c =
        chainOf({makePass(TextureFormat::R8G8B8, 1, 1, 1), makePass(TextureFormat::R8G8B8, 1, 1, 2),
                 makePass(TextureFormat::R8G8B8, 1, 1, 3), makePass(TextureFormat::R8G8B8, 1, 1, 4)});
    PlanOptions o;
    o.sampling = {filter(), perPixel(), perPixel(), perPixel()};
    const ChainPlan p = mustPlan(c, 64, 32, image::Encoding::Srgb, o);
    ASSERT_EQ(p.steps.size(), 1u);
    EXPECT_EQ(p.unfusedSteps, 4);
    const Step& s = p.steps[0];
    EXPECT_EQ(s.pass, 0);
    ASSERT_EQ(s.fused.size(), 3u);
    EXPECT_EQ(s.lastPass(), 3);
    // The values between the stages keep the rule and the salt of the steps they were: 8-bit, dithered, 0..2;
    // the step's own output the last one's, 3.
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(s.fused[static_cast<std::size_t>(k)].pass, k + 1);
        EXPECT_EQ(s.fused[static_cast<std::size_t>(k)].ditherSalt, static_cast<unsigned>(k));
        EXPECT_DOUBLE_EQ(s.fused[static_cast<std::size_t>(k)].ditherAmplitude, kDitherAmplitude);
        EXPECT_EQ(s.fused[static_cast<std::size_t>(k)].format, TextureFormat::R8G8B8);
    }
    EXPECT_EQ(s.ditherSalt, 3u);
    EXPECT_EQ(p.slots.size(), 1u);
    EXPECT_EQ(p.outputStep, 0);

    o.fuse = false;
    const ChainPlan apart = mustPlan(c, 64, 32, image::Encoding::Srgb, o);
    ASSERT_EQ(apart.steps.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_TRUE(apart.steps[i].fused.empty());
        EXPECT_EQ(apart.steps[i].ditherSalt, static_cast<unsigned>(i));
    }
}

TEST(PlanTest, FusionStopsAtScaleFormatFiltersAndLimits) {
    // pass 1 is scaled (its own size), pass 3 changes the format (a Convert between), pass 4 is a filter.
    const auto c = chainOf(
        {makePass(TextureFormat::R16G16B16A16F, 1, 1, 1), makePass(TextureFormat::R16G16B16A16F, 0.5, 0.5, 2),
         makePass(TextureFormat::R16G16B16A16F, 1, 1, 3), makePass(TextureFormat::R8G8B8A8, 1, 1, 4),
         makePass(TextureFormat::R8G8B8A8, 1, 1, 5), makePass(TextureFormat::R8G8B8A8, 1, 1, 6)});
    PlanOptions o;
    o.sampling = {perPixel(), perPixel(), perPixel(), perPixel(), filter(), perPixel()};
    const ChainPlan p = mustPlan(c, 64, 32, image::Encoding::Linear, o);
    // Pass steps: [0], [1 + 2], [3], [4 + 5] (the Convert before 3 and the Egress stay).
    std::vector<std::vector<int>> groups;
    for (const Step& s : p.steps) {
        if (s.kind == StepKind::Pass) {
            std::vector<int> g{s.pass};
            for (const FusedStage& f : s.fused) {
                g.push_back(f.pass);
            }
            groups.push_back(g);
        }
    }
    EXPECT_EQ(groups, (std::vector<std::vector<int>>{{0}, {1, 2}, {3}, {4, 5}}));
    // A float value between stages: no dither, the half limit.
    for (const Step& s : p.steps) {
        if (s.kind == StepKind::Pass && s.pass == 1) {
            ASSERT_EQ(s.fused.size(), 1u);
            EXPECT_DOUBLE_EQ(s.fused[0].outputLimit, 65504.0);
            EXPECT_DOUBLE_EQ(s.fused[0].ditherAmplitude, 0.0);
            EXPECT_EQ(s.width, 32);
        }
    }

    // Texture units: a stage that would take the program past its limit starts a new step.
    const auto d =
        chainOf({makePass(TextureFormat::R8G8B8, 1, 1, 1), makePass(TextureFormat::R8G8B8, 1, 1, 2),
                 makePass(TextureFormat::R8G8B8, 1, 1, 3)});
    PlanOptions u;
    u.sampling = {perPixel(2), perPixel(2), perPixel(2)};
    u.maxFusedTextureUnits = 5; // 1 (SourceColor) + 2 + 2 fit, + 2 more do not
    EXPECT_EQ(mustPlan(d, 8, 8, image::Encoding::Srgb, u).steps.size(), 2u);
    u.maxFusedTextureUnits = 16;
    u.maxFusedPasses = 2;
    EXPECT_EQ(mustPlan(d, 8, 8, image::Encoding::Srgb, u).steps.size(), 2u);
    // A pass the instance marked not fusable (a class with GPU work, a failed build) stays alone.
    u.maxFusedPasses = 32;
    u.sampling[1].fusable = false;
    EXPECT_EQ(mustPlan(d, 8, 8, image::Encoding::Srgb, u).steps.size(), 3u);
}

TEST(PlanTest, PassesBeforeOneThatIgnoresSourceColorAreLeftOut) {
    const auto c =
        chainOf({makePass(TextureFormat::R8G8B8, 0.5, 0.5, 1), makePass(TextureFormat::R8G8B8, 1, 1, 2),
                 makePass(TextureFormat::R8G8B8, 1, 1, 3), makePass(TextureFormat::R8G8B8, 1, 1, 4)});
    PlanOptions o;
    o.sampling.resize(4);
    o.sampling[2].usesSource = false; // pass 2 reads only SceneColor: passes 0 and 1 are not needed
    o.fuse = false;
    const ChainPlan p = mustPlan(c, 64, 32, image::Encoding::Srgb, o);
    ASSERT_EQ(p.steps.size(), 2u);
    EXPECT_EQ(p.steps[0].pass, 2);
    EXPECT_EQ(p.steps[1].pass, 3);
    EXPECT_EQ(p.steps[1].source, 0);
    // The scale of a pass left out still applies to the ones after it.
    EXPECT_EQ(p.steps[0].width, 32);
    ASSERT_EQ(p.skipped.size(), 2u);
    EXPECT_EQ(p.skipped[0].pass, 0);
    EXPECT_EQ(p.skipped[1].pass, 1);
    EXPECT_NE(p.skipped[0].reason.find("pass 2"), std::string::npos) << p.skipped[0].reason;
    EXPECT_NE(p.skipped[0].reason.find("does not sample SourceColor"), std::string::npos);
    EXPECT_EQ(p.slots.size(), 2u);

    // Nothing is left out when every pass reads the one before.
    o.sampling[2].usesSource = true;
    EXPECT_TRUE(mustPlan(c, 64, 32, image::Encoding::Srgb, o).skipped.empty());
}

TEST(PlanTest, AnIngestNoPassReadsIsLeftOut) {
    // An sRGB input to a float chain: the Ingest serves as the first pass's SourceColor and as SceneColor.
    const auto c = chainOf({makePass(TextureFormat::R16G16B16A16F, 1, 1, 1)});
    PlanOptions o;
    o.sampling.resize(1);
    EXPECT_EQ(kinds(mustPlan(c, 8, 8, image::Encoding::Srgb, o)),
              (std::vector<StepKind>{StepKind::Ingest, StepKind::Pass, StepKind::Egress}));
    o.sampling[0].usesSource = false;
    o.sampling[0].usesScene = false; // a generator: reads neither
    const ChainPlan p = mustPlan(c, 8, 8, image::Encoding::Srgb, o);
    EXPECT_EQ(kinds(p), (std::vector<StepKind>{StepKind::Pass, StepKind::Egress}));
    EXPECT_TRUE(p.skipped.empty()); // an Ingest is not a pass of the chain
    EXPECT_EQ(p.steps[1].source, 0);
}

} // namespace fusion

namespace {

// The memory limit (PPR014): the targets' total may reach the limit, not pass it by one byte.
TEST(PlanTest, PPR014TargetsAboveTheMemoryLimit) {
    runtime::LoadedChain c = chainOf({makePass(TextureFormat::R32G32B32A32F, 1.0, 1.0, 2)});
    c.chains.push_back(format::ChainDef{});
    c.chains.back().path = "chain.pp";
    const std::size_t bytes = mustPlan(c, 512, 512).targetBytes();
    EXPECT_GE(bytes, std::size_t{4} << 20); // at least the RGBA32F pass target
    PlanOptions o;
    o.maxTargetBytes = bytes;
    EXPECT_EQ(mustPlan(c, 512, 512, image::Encoding::Srgb, o).targetBytes(), bytes);

    o.maxTargetBytes = bytes - 1;
    Diagnostics diags;
    EXPECT_FALSE(planChain(c, 512, 512, image::Encoding::Srgb, o, diags).has_value());
    ASSERT_EQ(diags.all().size(), 1u) << formatDiagnostics(diags);
    EXPECT_EQ(diags.all()[0].code, "PPR014");
    EXPECT_EQ(diags.all()[0].location.file, "chain.pp");
    const std::string mib = std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB for a 512x512 input";
    EXPECT_NE(diags.all()[0].message.find(mib), std::string::npos) << diags.all()[0].message;
}

} // namespace
