// Fused programs on a real GL context (shader/PassFusion.h, docs/performance.md): a per-pixel pass run inside
// the program of the pass before it gives what it gives on its own, within one 8-bit step (the intermediate
// value is stored as its target would have stored it, with the same dither); filters may lead a fused step;
// a group whose program does not build runs pass by pass, and says why.
#include "GlHarness.h"
#include "TestSupport.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;

std::string material(const std::string& name) {
    return (sourceDir() / "materials" / "PostProcess" / (name + ".mat")).string();
}

int passSteps(const plan::ChainPlan& p) {
    return static_cast<int>(std::count_if(
        p.steps.begin(), p.steps.end(), [](const plan::Step& s) { return s.kind == plan::StepKind::Pass; }));
}

// The shipped materials whose shader reads SourceColor only at its own pixel, found by the runtime itself
// (materials that need a class or a scene to load are left out quietly).
std::vector<std::string> perPixelMaterials() {
    glContext();
    std::vector<std::string> out;
    const fs::path dir = scratchDir("fusion-discover");
    for (const auto& e : fs::directory_iterator(sourceDir() / "materials" / "PostProcess")) {
        const std::string name = e.path().stem().string();
        const std::string chain = writeChain(dir.string(), name + ".pp", "R8G8B8A8", {e.path().string()});
        Diagnostics quiet;
        auto loaded = runtime::loadChains({chain}, searchPaths(), registries(), {}, quiet);
        if (!loaded || quiet.hasErrors()) {
            continue;
        }
        auto inst = runtime::ChainInstance::create(std::move(*loaded), registries(), searchPaths(), 0, quiet);
        if (!inst) {
            continue;
        }
        const std::vector<plan::PassSampling> s = inst->sampling();
        if (!s.empty() && s[0].fusable && s[0].perPixelSource) {
            out.push_back(name);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

struct Difference {
    double max = 0.0; // largest |a - b| over every channel
    double mean = 0.0;
    double over = 0.0; // the fraction of channel values that differ by more than the `beyond` given
};

Difference compare(const reference::RefImage& a, const reference::RefImage& b, double beyond = 1e300) {
    Difference d;
    EXPECT_EQ(a.pixels.size(), b.pixels.size());
    const std::size_t n = std::min(a.pixels.size(), b.pixels.size());
    for (std::size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 4; ++c) {
            const double x = a.pixels[i][static_cast<std::size_t>(c)];
            const double y = b.pixels[i][static_cast<std::size_t>(c)];
            const double e = std::isnan(x) && std::isnan(y) ? 0.0 : std::fabs(x - y);
            d.max = std::max(d.max, std::isnan(e) ? 1e300 : e);
            d.mean += e;
            d.over += e > beyond ? 1.0 : 0.0;
        }
    }
    d.mean /= static_cast<double>(std::max<std::size_t>(1, n * 4));
    d.over /= static_cast<double>(std::max<std::size_t>(1, n * 4));
    return d;
}

TEST(FusionGLTest, ThePerPixelEffectsAreFound) {
    const std::vector<std::string> m = perPixelMaterials();
    for (const char* name :
         {"ColorInverse", "ColorSepia", "ColorMonochrome", "ColorPosterize", "ColorThermal"}) {
        EXPECT_NE(std::find(m.begin(), m.end(), name), m.end()) << name;
    }
    for (const char* name : {"ColorGBlurH", "ColorEdgeDetect", "ColorDown4", "ColorToneMap"}) {
        EXPECT_EQ(std::find(m.begin(), m.end(), name), m.end()) << name;
    }
}

// Inverse of an 8-bit value is exact, so the value a fused pass reads is the one its own pass would read: the
// two runs differ only where the larger program rounds the last pass's arithmetic differently. Half values
// are rounded to nearest between fused stages; llvmpipe's half targets round differently (nearer to
// truncation), so those differ by up to one half step (1/1024 at 1), which the thresholds of Posterize and
// Thermal may turn into a level on a few values.
TEST(FusionGLTest, EveryPerPixelEffectAfterAnotherGivesItsUnfusedResult) {
    const std::vector<std::string> materials = perPixelMaterials();
    ASSERT_GE(materials.size(), 10u);
    const fs::path dir = scratchDir("fusion-pairs");
    const image::Image input = makePattern(67, 43, 4, image::PixelType::U8);
    for (const char* format : {"R8G8B8", "R8G8B8A8", "R16G16B16A16F", "R32G32B32A32F"}) {
        const bool eightBit = std::string(format).rfind("R8", 0) == 0;
        for (const std::string& m : materials) {
            SCOPED_TRACE(std::string(format) + " ColorInverse + " + m);
            const std::string chain =
                writeChain(dir.string(), m + format + ".pp", format, {material("ColorInverse"), material(m)});
            auto fused = runChain({chain}, input);
            auto apart = runChain({chain}, input, {}, 4, true, false);
            ASSERT_TRUE(fused && apart);
            EXPECT_EQ(passSteps(fused->plan), 1);
            EXPECT_EQ(passSteps(apart->plan), 2);
            ASSERT_FALSE(fused->plan.steps.empty());
            ASSERT_EQ(fused->reports.size(), 2u);
            EXPECT_EQ(fused->reports[1].fusedStage, 1);
            EXPECT_EQ(fused->reports[1].step, fused->reports[0].step);
            const bool half = std::string(format) == "R16G16B16A16F";
            const Difference d = compare(fused->ref, apart->ref, 2.5 / 1024.0);
            if (eightBit) {
                EXPECT_LE(d.max, 1.0 / 255.0 + 1e-9);
                EXPECT_LE(d.mean, 0.02 / 255.0);
            } else if (half) {
                EXPECT_LE(d.mean, 0.5 / 1024.0);
                EXPECT_LE(d.over, 0.02);
            } else {
                EXPECT_LE(d.max, 1e-4);
                EXPECT_LE(d.mean, 1e-6);
            }
        }
    }
}

// All of them in one chain: one program, its stages' names apart, the result that of the passes one by one.
TEST(FusionGLTest, EveryPerPixelEffectInOneChainRunsAsOneProgram) {
    std::vector<std::string> chainMaterials;
    for (const std::string& m : perPixelMaterials()) {
        chainMaterials.push_back(material(m));
    }
    const fs::path dir = scratchDir("fusion-all");
    const image::Image input = makePattern(53, 29, 4, image::PixelType::U8);
    for (const char* format : {"R8G8B8A8", "R32G32B32A32F"}) {
        SCOPED_TRACE(format);
        const std::string chain =
            writeChain(dir.string(), std::string("all") + format + ".pp", format, chainMaterials);
        auto fused = runChain({chain}, input);
        auto apart = runChain({chain}, input, {}, 4, true, false);
        ASSERT_TRUE(fused && apart);
        EXPECT_EQ(passSteps(fused->plan), 1);
        EXPECT_EQ(passSteps(apart->plan), static_cast<int>(chainMaterials.size()));
        EXPECT_TRUE(allFinite(fused->ref));
        // Thresholds along the chain (Posterize, Clipper) may turn a last-digit difference into a step, so
        // this bounds the typical difference; the pairs above bound the largest.
        const Difference d = compare(fused->ref, apart->ref);
        EXPECT_LE(d.mean, 0.25 / 255.0) << "max " << d.max;
    }
}

TEST(FusionGLTest, AFilterLeadsAndPerPixelPassesFollow) {
    const fs::path dir = scratchDir("fusion-filter");
    const std::string chain =
        writeChain(dir.string(), "blur-sepia.pp", "R8G8B8",
                   {material("ColorGBlurH"), material("ColorSepia"), material("ColorMonochrome")});
    const image::Image input = makePattern(40, 24, 4, image::PixelType::U8);
    auto fused = runChain({chain}, input);
    auto apart = runChain({chain}, input, {}, 4, true, false);
    ASSERT_TRUE(fused && apart);
    const plan::Step* step = nullptr;
    for (const plan::Step& s : fused->plan.steps) {
        if (s.kind == plan::StepKind::Pass) {
            step = &s;
        }
    }
    ASSERT_NE(step, nullptr);
    EXPECT_EQ(passSteps(fused->plan), 1);
    EXPECT_EQ(step->pass, 0);
    ASSERT_EQ(step->fused.size(), 2u);
    EXPECT_LE(compare(fused->ref, apart->ref).max, 1.0 / 255.0 + 1e-9);
}

// Two shaders that include a helper without #pragma once: one program would define it twice. The passes
// then run one by one, with the same result as without fusion, and the runtime says why.
TEST(FusionGLTest, AGroupWhoseProgramDoesNotBuildRunsPassByPass) {
    const fs::path dir = scratchDir("fusion-fallback");
    writeFile(dir / "helper.glsl", "vec3 twice(vec3 c) { return c * 2.0; }\n");
    writeFile(dir / "Twice.frag", "#include \"helper.glsl\"\nout vec4 fragColor;\nin vec2 vTexCoord;\n"
                                  "uniform sampler2D SourceColor;\n"
                                  "void main() { vec4 c = texture(SourceColor, vTexCoord); "
                                  "fragColor = vec4(twice(c.rgb), c.a); }\n");
    writeFile(dir / "Twice.mat", "<Material Version=\"1\"><Shader Fragment=\"Twice.frag\"/></Material>\n");
    const std::string chain = writeChain(dir.string(), "twice.pp", "R32G32B32A32F",
                                         {(dir / "Twice.mat").string(), (dir / "Twice.mat").string()});
    image::Image input = makePattern(8, 4, 4, image::PixelType::F32, 0.0, 1.0);
    auto run = runChain({chain}, input);
    ASSERT_TRUE(run);
    EXPECT_EQ(passSteps(run->plan), 2);
    const std::vector<std::string>& notes = run->instance->fusionNotes();
    ASSERT_EQ(notes.size(), 2u);
    EXPECT_NE(notes[1].find("did not build"), std::string::npos) << notes[1];
    const reference::RefImage in = reference::fromImage(input);
    for (std::size_t i = 0; i < in.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(run->ref.pixels[i][static_cast<std::size_t>(c)],
                        in.pixels[i][static_cast<std::size_t>(c)] * 4.0, 1e-6);
        }
    }
}

// Shaders that declare their own output (as the shader contract allows) fuse too; values stay exact in float.
TEST(FusionGLTest, ShadersWithTheirOwnOutputsFuse) {
    const fs::path dir = scratchDir("fusion-own-output");
    auto gain = [&](const std::string& name, const char* g) {
        writeFile(dir / (name + ".frag"),
                  "layout(location = 0) out vec4 result;\n"
                  "uniform sampler2D SourceColor;\nuniform float Gain;\n"
                  "void main() { vec4 c = texelFetch(SourceColor, ivec2(gl_FragCoord.xy), 0); "
                  "result = vec4(c.rgb * Gain, c.a); }\n");
        writeFile(dir / (name + ".mat"), "<Material Version=\"1\"><Shader Fragment=\"" + name +
                                             ".frag\"/><Float Name=\"Gain\">" + g + "</Float></Material>\n");
        return (dir / (name + ".mat")).string();
    };
    const std::string chain =
        writeChain(dir.string(), "gain.pp", "R32G32B32A32F", {gain("Up", "8"), gain("Down", "0.0625")});
    image::Image input = makePattern(9, 5, 4, image::PixelType::F32, -2.0, 3.0);
    auto run = runChain({chain}, input);
    ASSERT_TRUE(run);
    EXPECT_EQ(passSteps(run->plan), 1);
    ASSERT_EQ(run->reports.size(), 2u);
    EXPECT_TRUE(run->reports[1].outputRule);
    const reference::RefImage in = reference::fromImage(input);
    for (std::size_t i = 0; i < in.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(run->ref.pixels[i][static_cast<std::size_t>(c)],
                      in.pixels[i][static_cast<std::size_t>(c)] * 0.5);
        }
        EXPECT_EQ(run->ref.pixels[i][3], in.pixels[i][3]);
    }
}

} // namespace
} // namespace ppfx::test

namespace ppfx::test {
namespace {

// A chain whose middle pass has EffectWeight 0 (a <Float> inside its <Pass>).
std::string weightChain(const fs::path& dir, const std::string& name, const std::string& format,
                        const std::vector<std::string>& materials, std::size_t zeroPass) {
    std::string text = "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General TextureFormat=\"" +
                       format + "\"/>\n";
    for (std::size_t i = 0; i < materials.size(); ++i) {
        text += "  <Pass Material=\"" + materials[i] + "\">" +
                (i == zeroPass ? "<Float Name=\"EffectWeight\">0</Float>" : "") + "</Pass>\n";
    }
    return writeFile(dir / name, text + "</PostProcess>\n").string();
}

// EffectWeight 0 on a pass that then returns its input: it does not run, alone or inside a fused program, and
// the result is that of the chain without it.
TEST(FusionGLTest, APassWithEffectWeightZeroIsLeftOut) {
    const fs::path dir = scratchDir("fusion-weight");
    const std::string with =
        weightChain(dir, "with.pp", "R8G8B8",
                    {material("ColorSepia"), material("ColorMonochrome"), material("ColorInverse")}, 1);
    const std::string without =
        writeChain(dir.string(), "without.pp", "R8G8B8", {material("ColorSepia"), material("ColorInverse")});
    const image::Image input = makePattern(31, 17, 4, image::PixelType::U8);
    auto expected = runChain({without}, input);
    ASSERT_TRUE(expected);
    for (bool fuse : {true, false}) {
        SCOPED_TRACE(fuse ? "fused" : "pass by pass");
        auto run = runChain({with}, input, {}, 4, true, fuse);
        ASSERT_TRUE(run);
        ASSERT_EQ(run->reports.size(), 3u);
        EXPECT_NE(run->reports[1].leftOut.find("EffectWeight is 0"), std::string::npos);
        EXPECT_TRUE(run->reports[0].leftOut.empty());
        EXPECT_TRUE(run->reports[2].leftOut.empty());
        EXPECT_EQ(run->output.pixels, expected->output.pixels);
    }
}

// A pass that returns SceneColor at weight 0 is not the identity of its input: it runs.
TEST(FusionGLTest, APassThatReturnsSceneColorAtWeightZeroStillRuns) {
    const fs::path dir = scratchDir("fusion-weight-scene");
    writeFile(dir / "ToScene.frag",
              "#include \"common/postprocess.glsl\"\nuniform sampler2D SourceColor;\n"
              "uniform sampler2D SceneColor;\nuniform float EffectWeight;\nvoid main() {\n"
              "    ivec2 p = ivec2(gl_FragCoord.xy);\n"
              "    fragColor = ppfx_blend(texelFetch(SceneColor, p, 0), texelFetch(SourceColor, p, 0), "
              "EffectWeight);\n}\n");
    writeFile(dir / "ToScene.mat", "<Material Version=\"1\"><Shader Fragment=\"ToScene.frag\"/>"
                                   "<Float Name=\"EffectWeight\">1</Float></Material>\n");
    const std::string chain = weightChain(dir, "scene.pp", "R8G8B8A8",
                                          {material("ColorInverse"), (dir / "ToScene.mat").string()}, 1);
    const image::Image input = makePattern(9, 6, 4, image::PixelType::U8);
    for (bool fuse : {true, false}) {
        auto run = runChain({chain}, input, {}, 4, true, fuse);
        ASSERT_TRUE(run);
        EXPECT_TRUE(run->reports[1].leftOut.empty()) << run->reports[1].leftOut;
        EXPECT_EQ(run->output.pixels, input.pixels); // the scene, not the inverted source
    }
}

} // namespace
} // namespace ppfx::test
