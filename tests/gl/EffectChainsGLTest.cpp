// Every effect of the library, as shipped (its chain, its format, its special class), pass by pass against
// the references: pass n is checked on what the GPU really produced for passes 0..n-1, so each comparison
// holds one pass to its formula, with the class's pushed values and this frame's timers.
#include "GlHarness.h"
#include "ReferenceCheck.h"
#include "TestSupport.h"
#include "runtime/ChainLoader.h"

#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;

class EffectChainTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EffectChainTest, EveryPassMatchesItsReference) {
    Diagnostics d;
    auto full = runtime::loadChains({(sourceDir() / "effects" / (GetParam() + ".pp")).string()},
                                    searchPaths(), registries(), {}, d);
    ASSERT_TRUE(full) << formatDiagnostics(d);
    const bool floatChain = format::isFloatFormat(full->passes.front().format);
    // Float chains get linear float input beyond [0,1]; 8-bit chains 8-bit input (no colour conversion either
    // way).
    image::Image input = floatChain ? makePattern(96, 64, 4, image::PixelType::F32, 0.0, 4.0, 3)
                                    : makePattern(96, 64, 4, image::PixelType::U8, 0.0, 1.0, 3);
    // Bright blocks, so bright passes (Bloom, Glow) let something through for the passes after them to work
    // on.
    for (int y = 0; y < input.height; ++y) {
        for (int x = 0; x < input.width; ++x) {
            if (x % 48 < 24 && y % 32 < 16) {
                for (int k = 0; k < 3; ++k) {
                    input.store(x, y, k, floatChain ? 3.0f : 1.0f);
                }
                input.store(x, y, 3,
                            (x / 48 + y / 32) % 2 == 0 ? 0.3f : 1.0f); // and some transparency (Glow's mask)
            }
        }
    }
    const reference::RefImage scene = reference::fromImage(input);
    reference::RefImage previous = scene;
    runtime::FrameTime t;
    t.time = 1.7;
    t.seed = 2;
    for (std::size_t n = 1; n <= full->passes.size(); ++n) {
        runtime::LoadedChain prefix = *full;
        prefix.passes.resize(n);
        for (runtime::LoadedController& c : prefix.controllers) {
            c.passCount = std::min(c.passCount, static_cast<int>(n) - c.firstPass);
        }
        const std::string format = format::textureFormatName(prefix.passes.back().format);
        auto run = runLoadedChain(std::move(prefix), input, t, format == "R8G8B8" ? 3 : 4);
        ASSERT_TRUE(run);
        const runtime::LoadedPass& pass = run->instance->chain().passes[n - 1];
        const ReferenceResult r = checkPass(pass, format, previous, scene, run->ref, t.seed);
        EXPECT_EQ(r.failures, 0) << GetParam() << ": pass " << n - 1 << " (" << pass.name() << ")";
        previous = run->ref;
    }
}

std::vector<std::string> effectNames() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(sourceDir() / "effects")) {
        if (e.path().extension() == ".pp") {
            out.push_back(e.path().stem().string());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

INSTANTIATE_TEST_SUITE_P(Library, EffectChainTest, ::testing::ValuesIn(effectNames()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

} // namespace
} // namespace ppfx::test
