// The runtime's contract on a real GL context: kernels, both sampler kinds, scaled targets, float ranges,
// SourceColor/SceneColor binding, several chains in sequence, classes and the clock, several contexts.
#include "GlHarness.h"
#include "TestSupport.h"
#include "gpu/ImageTransfer.h"
#include "runtime/ChainLoader.h"

#include <cmath>
#include <cstdio>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;

// A material "Shift" that samples one pixel to the left, through sampler2D (normalized) or sampler2DRect.
std::string writeShiftMaterial(const fs::path& dir, bool rect) {
    const std::string shader = rect ? R"(
uniform sampler2DRect SourceColor;
uniform vec2 TexelKernel[1];
in vec2 vSourcePixel;
out vec4 fragColor;
void main() { fragColor = texture(SourceColor, vSourcePixel + TexelKernel[0]); }
)"
                                    : R"(
uniform sampler2D SourceColor;
uniform vec2 TexelKernel[1];
in vec2 vTexCoord;
out vec4 fragColor;
void main() { fragColor = texture(SourceColor, vTexCoord + TexelKernel[0]); }
)";
    writeFile(dir / "shift.frag", shader);
    writeFile(dir / "Shift.mat", R"(<?xml version="1.0"?>
<Material Version="1">
  <Shader Fragment="shift.frag"/>
  <Float2 Name="PixelKernel[0]">-1 0</Float2>
  <Float2 Name="TexelKernel[0]">0 0</Float2>
</Material>
)");
    return (dir / "Shift.mat").string();
}

struct ShiftCase {
    int w, h;
    bool rect;
    const char* format;
};

class ShiftTest : public ::testing::TestWithParam<ShiftCase> {};

TEST_P(ShiftTest, KernelOfMinusOnePixelShiftsByExactlyOnePixel) {
    const ShiftCase c = GetParam();
    const fs::path dir = scratchDir("shift");
    const std::string mat = writeShiftMaterial(dir, c.rect);
    const std::string chain = writeChain(dir.string(), "shift.pp", c.format, {mat});
    const bool fl = std::string(c.format).find('F') != std::string::npos;
    image::Image in = makePattern(c.w, c.h, 4, fl ? image::PixelType::F32 : image::PixelType::U8,
                                  fl ? -2.0 : 0.0, fl ? 3.0 : 1.0, 7);
    auto run = runChain({chain}, in, {}, 4);
    ASSERT_TRUE(run);
    ASSERT_EQ(run->output.width, c.w);
    ASSERT_EQ(run->output.height, c.h);
    long mismatches = 0;
    for (int y = 0; y < c.h; ++y) {
        for (int x = 0; x < c.w; ++x) {
            const int sx = std::max(0, x - 1); // clamp-to-edge repeats column 0
            for (int k = 0; k < 4; ++k) {
                if (run->output.sample(x, y, k) != in.sample(sx, y, k) && ++mismatches < 4) {
                    ADD_FAILURE() << "pixel " << x << "," << y << " channel " << k << ": "
                                  << run->output.sample(x, y, k) << " != input(" << sx << "," << y << ") "
                                  << in.sample(sx, y, k);
                }
            }
        }
    }
    EXPECT_EQ(mismatches, 0);
    EXPECT_EQ(run->reports[0].sourceRect, c.rect);
    // TexelKernel: normalized for sampler2D, pixels for sampler2DRect.
    for (const auto& [name, v] : run->reports[0].uniforms) {
        if (name == "TexelKernel[0]") {
            EXPECT_DOUBLE_EQ(v[0], c.rect ? -1.0 : -1.0 / c.w);
            EXPECT_DOUBLE_EQ(v[1], 0.0);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Sizes, ShiftTest,
    ::testing::Values(ShiftCase{1, 1, false, "R8G8B8A8"}, ShiftCase{1, 1, true, "R8G8B8A8"},
                      ShiftCase{7, 3, false, "R8G8B8A8"}, ShiftCase{7, 3, true, "R8G8B8A8"},
                      ShiftCase{7, 3, true, "R32G32B32A32F"}, ShiftCase{3840, 2160, false, "R8G8B8A8"},
                      ShiftCase{3840, 2160, true, "R8G8B8A8"}),
    [](const ::testing::TestParamInfo<ShiftCase>& i) {
        return std::to_string(i.param.w) + "x" + std::to_string(i.param.h) +
               (i.param.rect ? "_rect_" : "_2d_") + i.param.format;
    });

// A pass writing TargetDimension into its float target: what it sees must be the size it writes.
TEST(RuntimeGLTest, TargetDimensionIsTheWrittenTargetSizeInScaledPasses) {
    const fs::path dir = scratchDir("targetdim");
    writeFile(dir / "td.frag", R"(
uniform vec2 TargetDimension;
uniform sampler2D SourceColor;
in vec2 vTexCoord;
out vec4 fragColor;
void main() { fragColor = vec4(TargetDimension, texture(SourceColor, vTexCoord).r, 1.0); }
)");
    writeFile(dir / "Half.mat", R"(<Material Version="1"><Shader Fragment="td.frag"/>
  <Float Name="ScaleX">0.5</Float><Float Name="fScaleY">0.25</Float><Float2 Name="TargetDimension">0 0</Float2></Material>)");
    writeFile(dir / "Same.mat", R"(<Material Version="1"><Shader Fragment="td.frag"/></Material>)");
    writeFile(dir / "Up.mat", R"(<Material Version="1"><Shader Fragment="td.frag"/>
  <Float Name="fScaleX">2</Float><Float Name="ScaleY">4</Float></Material>)");
    const std::string chain1 =
        writeChain(dir.string(), "a.pp", "R32G32B32A32F", {(dir / "Half.mat").string()});
    const std::string chain2 = writeChain(dir.string(), "b.pp", "R32G32B32A32F",
                                          {(dir / "Half.mat").string(), (dir / "Same.mat").string()});
    const std::string chain3 = writeChain(dir.string(), "c.pp", "R32G32B32A32F",
                                          {(dir / "Half.mat").string(), (dir / "Up.mat").string()});
    for (auto [w, h] : {std::pair{7, 3}, std::pair{64, 32}, std::pair{1, 1}, std::pair{1001, 17}}) {
        image::Image in = makePattern(w, h, 4, image::PixelType::F32);
        const int ew = std::max(1, static_cast<int>(std::ceil(w * 0.5 - 1e-9)));
        const int eh = std::max(1, static_cast<int>(std::ceil(h * 0.25 - 1e-9)));
        for (const std::string& c : {chain1, chain2}) {
            auto run = runChain({c}, in);
            ASSERT_TRUE(run);
            ASSERT_EQ(run->output.width, ew) << w << "x" << h;
            ASSERT_EQ(run->output.height, eh);
            EXPECT_EQ(run->output.sample(0, 0, 0), static_cast<float>(ew));
            EXPECT_EQ(run->output.sample(ew - 1, eh - 1, 1), static_cast<float>(eh));
        }
        auto run = runChain({chain3}, in);
        ASSERT_TRUE(run);
        EXPECT_EQ(run->output.width, w); // scales multiplying back to 1 restore the input size
        EXPECT_EQ(run->output.height, h);
        EXPECT_EQ(run->output.sample(0, 0, 0), static_cast<float>(w));
        EXPECT_EQ(run->output.sample(0, 0, 1), static_cast<float>(h));
    }
}

TEST(RuntimeGLTest, HalfFloatChainKeepsValuesAboveOneAndBelowZeroThroughEveryPass) {
    const fs::path dir = scratchDir("range");
    image::Image in = image::Image::allocate(4, 2, 4, image::PixelType::F32, image::Encoding::Linear);
    const float values[4] = {2.5f, -0.75f, 100.0f, -3.0f};
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 4; ++x) {
            for (int k = 0; k < 3; ++k) {
                in.store(x, y, k, values[(x + k) % 4] * (y + 1));
            }
            in.store(x, y, 3, 1.0f);
        }
    }
    for (int passes = 1; passes <= 4; ++passes) {
        std::vector<std::string> mats(static_cast<std::size_t>(passes), "PostProcess/ColorInverse.mat");
        const std::string chain =
            writeChain(dir.string(), "inv" + std::to_string(passes) + ".pp", "R16G16B16A16F", mats);
        auto run = runChain({chain}, in);
        ASSERT_TRUE(run);
        for (int y = 0; y < 2; ++y) {
            for (int x = 0; x < 4; ++x) {
                for (int k = 0; k < 3; ++k) {
                    const float v = in.sample(x, y, k);
                    const float expect = passes % 2 == 1 ? 1.0f - v : v;
                    EXPECT_NEAR(run->output.sample(x, y, k), expect, std::fabs(expect) / 1024 + 1e-6)
                        << passes << " passes, pixel " << x << "," << y;
                }
            }
        }
    }
}

TEST(RuntimeGLTest, SceneColorIsTheInputForEveryPassAndSourceColorThePreviousOutput) {
    const fs::path dir = scratchDir("binding");
    // out = SourceColor - SceneColor + 0.5: after Inverse, 1 - 2c + 0.5.
    writeFile(dir / "diff.frag", R"(
uniform sampler2D SourceColor;
uniform sampler2D SceneColor;
in vec2 vTexCoord;
out vec4 fragColor;
void main() { fragColor = texture(SourceColor, vTexCoord) - texture(SceneColor, vTexCoord) + vec4(0.5, 0.5, 0.5, 0.0); }
)");
    writeFile(dir / "Diff.mat", R"(<Material Version="1"><Shader Fragment="diff.frag"/></Material>)");
    const std::string chain = writeChain(dir.string(), "c.pp", "R32G32B32A32F",
                                         {"PostProcess/ColorInverse.mat", "PostProcess/ColorInverse.mat",
                                          "PostProcess/ColorInverse.mat", (dir / "Diff.mat").string()});
    image::Image in = makePattern(9, 5, 4, image::PixelType::F32);
    for (bool fuse : {false, true}) {
        SCOPED_TRACE(fuse ? "fused" : "pass by pass");
        auto run = runChain({chain}, in, {}, 4, true, fuse);
        ASSERT_TRUE(run);
        for (int y = 0; y < 5; ++y) {
            for (int x = 0; x < 9; ++x) {
                for (int k = 0; k < 3; ++k) {
                    const double c = in.sample(x, y, k);
                    EXPECT_NEAR(run->output.sample(x, y, k), 1.0 - 2.0 * c + 0.5,
                                4e-6); // float32 arithmetic of 4 passes
                }
            }
        }
        // Four same-size passes ping-pong over two pooled targets; fused (all four read their own pixel, the
        // last SceneColor too), they are one step with one target.
        EXPECT_EQ(run->plan.slots.size(), fuse ? 1u : 2u);
    }
}

TEST(RuntimeGLTest, SeveralChainsRunInSequenceAsOneChain) {
    image::Image in = makePattern(33, 17, 3, image::PixelType::U8);
    const std::string inv = (sourceDir() / "effects/Inverse.pp").string();
    auto run = runChain({inv, inv}, in, {}, 3);
    ASSERT_TRUE(run);
    EXPECT_EQ(run->output.pixels, in.pixels); // inverse twice, exactly, in 8 bits
    auto once = runChain({inv}, in, {}, 3);
    ASSERT_TRUE(once);
    EXPECT_NE(once->output.pixels, in.pixels);
}

TEST(RuntimeGLTest, R8G8B8TargetsKeepAlphaOne) {
    image::Image in = makePattern(8, 8, 4, image::PixelType::U8); // alpha 0.25..1
    auto run = runChain({(sourceDir() / "effects/Inverse.pp").string()}, in, {}, 4);
    ASSERT_TRUE(run);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            EXPECT_EQ(run->output.sample(x, y, 3), 1.0f);
        }
    }
}

TEST(RuntimeGLTest, OldFilmFollowsTheDeterministicClock) {
    image::Image in = makePattern(64, 48, 3, image::PixelType::U8);
    const std::string chain = (sourceDir() / "effects/OldFilm.pp").string();
    runtime::FrameTime t;
    t.time = 1.25;
    auto a = runChain({chain}, in, t, 3);
    auto b = runChain({chain}, in, t, 3);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->output.pixels, b->output.pixels);
    // The class drives Timer and ScratchPos: frac(t/2) and t.
    const runtime::ParameterBlock& p = a->instance->chain().passes[0].params;
    EXPECT_DOUBLE_EQ(p.scalar("ScratchPos", -1), 0.625);
    EXPECT_DOUBLE_EQ(p.scalar("Timer", -1), 1.25);
    t.time = 0.4; // a different time gives a different picture (the original's Timer stayed 0)
    auto c = runChain({chain}, in, t, 3);
    ASSERT_TRUE(c);
    EXPECT_NE(a->output.pixels, c->output.pixels);
    // --seed changes the procedural dust and scratches, and only through them.
    t.time = 1.25;
    t.seed = 99;
    auto d = runChain({chain}, in, t, 3);
    ASSERT_TRUE(d);
    EXPECT_NE(a->output.pixels, d->output.pixels);
}

TEST(RuntimeGLTest, ShaderErrorsPointAtTheLineOfTheIncludedFile) {
    const fs::path dir = scratchDir("shadererr");
    writeFile(dir / "lib.glsl", "// helper\nfloat helper(float x) {\n    return x * undefinedThing;\n}\n");
    writeFile(dir / "main.frag",
              "#include \"lib.glsl\"\nout vec4 fragColor;\nvoid main() { fragColor = vec4(helper(1.0)); }\n");
    writeFile(dir / "Bad.mat", R"(<Material Version="1"><Shader Fragment="main.frag"/></Material>)");
    const std::string chain = writeChain(dir.string(), "c.pp", "R8G8B8", {(dir / "Bad.mat").string()});
    glContext();
    Diagnostics diags;
    auto loaded = runtime::loadChains({chain}, searchPaths(), registries(), {}, diags);
    ASSERT_TRUE(loaded);
    auto inst = runtime::ChainInstance::create(std::move(*loaded), registries(), searchPaths(), 0, diags);
    EXPECT_EQ(inst, nullptr);
    ASSERT_TRUE(diags.has("PPS004")) << formatDiagnostics(diags);
    bool found = false;
    for (const Diagnostic& d : diags.all()) {
        if (d.code == "PPS004" && fs::path(d.location.file).filename() == "lib.glsl" &&
            d.location.line == 3) {
            found = true;
        }
    }
    EXPECT_TRUE(found) << formatDiagnostics(diags);
}

TEST(RuntimeGLTest, TwoChainsOnTwoContextsInOneProcess) {
    image::Image in = makePattern(16, 8, 3, image::PixelType::U8);
    Diagnostics d;
    auto c1 = gpu::EglContext::create({}, d);
    auto c2 = gpu::EglContext::create({}, d);
    ASSERT_TRUE(c1 && c2) << formatDiagnostics(d);
    std::vector<std::unique_ptr<runtime::ChainInstance>> inst;
    std::vector<gpu::TextureHandle> tex;
    plan::PlanOptions po;
    for (auto* c : {c1.get(), c2.get()}) {
        c->makeCurrent();
        auto chain = runtime::loadChains({(sourceDir() / "effects/Inverse.pp").string()}, searchPaths(),
                                         registries(), {}, d);
        ASSERT_TRUE(chain);
        inst.push_back(runtime::ChainInstance::create(std::move(*chain), registries(), searchPaths(), 0, d));
        ASSERT_TRUE(inst.back() && inst.back()->prepare(16, 8, image::Encoding::Srgb, po, d))
            << formatDiagnostics(d);
        tex.push_back(gpu::uploadImage(in));
    }
    for (int round = 0; round < 2; ++round) {
        for (int i = 0; i < 2; ++i) {
            (i == 0 ? c1 : c2)->makeCurrent();
            auto out = inst[static_cast<std::size_t>(i)]->run(tex[static_cast<std::size_t>(i)].get(), {}, 3,
                                                              image::PixelType::U8, image::Encoding::Srgb, d);
            ASSERT_TRUE(out);
            EXPECT_EQ(out->sample(3, 2, 0), 1.0f - in.sample(3, 2, 0));
        }
    }
    // Destroy in context order so each instance's GL objects go with its own context.
    c2->makeCurrent();
    inst[1].reset();
    tex[1].reset();
    c1->makeCurrent();
    inst[0].reset();
    tex[0].reset();
}

} // namespace
} // namespace ppfx::test

namespace ppfx::test {
namespace {

// The corpus on the GPU: every shipped effect compiles, links, binds and renders a frame.
TEST(CorpusGLTest, EveryShippedEffectCompilesAndRuns) {
    int count = 0;
    for (const auto& e : std::filesystem::directory_iterator(sourceDir() / "effects")) {
        if (e.path().extension() != ".pp") {
            continue;
        }
        ++count;
        image::Image in = makePattern(31, 17, 3, image::PixelType::U8);
        auto run = runChain({e.path().string()}, in, {}, 3);
        ASSERT_TRUE(run) << e.path();
        EXPECT_EQ(run->output.width, 31) << e.path();
        EXPECT_TRUE(run->diagnostics.empty()) << e.path() << ": " << run->diagnostics;
    }
    EXPECT_GE(count, 7);
}

} // namespace
} // namespace ppfx::test

namespace ppfx::test {
namespace {

// Two passes of one material share its compiled program but not its values.
TEST(RuntimeGLTest, PassesOfOneMaterialKeepTheirOwnParameterValues) {
    const auto dir = scratchDir("shared-material");
    const std::string chain = writeFile(dir / "c.pp", R"(<PostProcess Version="1">
  <General TextureFormat="R32G32B32A32F"/>
  <Pass Material="PostProcess/ColorInverse.mat"><Float Name="EffectWeight">0.25</Float></Pass>
  <Pass Material="PostProcess/ColorInverse.mat"><Float Name="EffectWeight">1</Float></Pass>
  <Pass Material="PostProcess/ColorInverse.mat"/>
</PostProcess>
)")
                                  .string();
    image::Image in = makePattern(5, 4, 4, image::PixelType::F32);
    auto run = runChain({chain}, in);
    ASSERT_TRUE(run);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 5; ++x) {
            const double c = in.sample(x, y, 0);
            const double p1 = c + (1 - 2 * c) * 0.25; // EffectWeight 0.25
            const double p3 = p1;                     // two full inversions
            EXPECT_NEAR(run->output.sample(x, y, 0), p3, 1e-5);
        }
    }
    EXPECT_EQ(run->reports[0].uniforms.front().second[0], 0.25);
}

} // namespace
} // namespace ppfx::test

namespace ppfx::test {
namespace {

// Both EGL platforms give a working context where they exist (on Mesa the device platform offers llvmpipe's
// software device; on NVIDIA servers the GPU).
TEST(EglPlatformTest, DeviceAndSurfacelessPlatformsBothRender) {
    for (gpu::EglPlatform platform : {gpu::EglPlatform::Surfaceless, gpu::EglPlatform::Device}) {
        Diagnostics d;
        gpu::ContextOptions o;
        o.platform = platform;
        auto ctx = gpu::EglContext::create(o, d);
        if (!ctx) {
            ASSERT_TRUE(d.has("PPG001")) << formatDiagnostics(d);
            std::printf("[  skipped ] platform %d unavailable: %s", static_cast<int>(platform),
                        formatDiagnostics(d).c_str());
            continue;
        }
        EXPECT_FALSE(ctx->renderer().empty());
        EXPECT_GE(ctx->maxTextureSize(), 4096);
        auto chain = runtime::loadChains({(sourceDir() / "effects/Inverse.pp").string()}, searchPaths(),
                                         registries(), {}, d);
        ASSERT_TRUE(chain);
        auto inst = runtime::ChainInstance::create(std::move(*chain), registries(), searchPaths(), 0, d);
        ASSERT_TRUE(inst) << formatDiagnostics(d);
        plan::PlanOptions po;
        ASSERT_TRUE(inst->prepare(4, 4, image::Encoding::Srgb, po, d));
        image::Image in = makePattern(4, 4, 3, image::PixelType::U8);
        gpu::TextureHandle tex = gpu::uploadImage(in);
        auto out = inst->run(tex.get(), {}, 3, image::PixelType::U8, image::Encoding::Srgb, d);
        ASSERT_TRUE(out);
        EXPECT_EQ(out->sample(1, 2, 1), 1.0f - in.sample(1, 2, 1));
        tex.reset();
        inst.reset();
    }
    glContext(); // the shared context is current again for the other tests
}

TEST(EglPlatformTest, AMissingDeviceIndexIsAClearError) {
    Diagnostics d;
    gpu::ContextOptions o;
    o.platform = gpu::EglPlatform::Device;
    o.deviceIndex = 999;
    EXPECT_EQ(gpu::EglContext::create(o, d), nullptr);
    EXPECT_TRUE(d.has("PPG001")) << formatDiagnostics(d);
    glContext();
}

} // namespace
} // namespace ppfx::test
