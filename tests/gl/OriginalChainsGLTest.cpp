// Chains written for the original engine (passes naming Data/Effects/PostProcess/<Name>.plfx) run unchanged:
// each resolves to the same materials as our effect of that name and renders without a diagnostic.
#include "GlHarness.h"
#include "TestSupport.h"
#include "format/MaterialResolver.h"
#include "runtime/ChainLoader.h"

#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> materialsOf(const fs::path& chain) {
    Diagnostics d;
    auto c = runtime::loadChains({chain.string()}, searchPaths(), registries(), {}, d);
    EXPECT_TRUE(c) << chain << ":\n" << formatDiagnostics(d);
    EXPECT_TRUE(d.empty()) << chain << ":\n" << formatDiagnostics(d);
    std::vector<std::string> out;
    if (c) {
        for (const runtime::LoadedPass& p : c->passes) {
            out.push_back(p.def.materialPath);
        }
    }
    return out;
}

class OriginalChainTest : public ::testing::TestWithParam<std::string> {};

TEST_P(OriginalChainTest, ResolvesToOurMaterialsAndRuns) {
    const fs::path original = testDataDir() / "original-chains" / (GetParam() + ".pp");
    const fs::path ours = sourceDir() / "effects" / (GetParam() + ".pp");
    ASSERT_TRUE(fs::exists(ours)) << "no effect " << ours;
    EXPECT_EQ(materialsOf(original), materialsOf(ours));
    image::Image in = makePattern(48, 40, 3, image::PixelType::U8);
    auto run = runChain({original.string()}, in, {}, 3);
    ASSERT_TRUE(run);
    EXPECT_TRUE(run->diagnostics.empty()) << run->diagnostics;
    EXPECT_EQ(run->output.width, 48);
    EXPECT_EQ(run->output.height, 40);
}

std::vector<std::string> names() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(testDataDir() / "original-chains")) {
        out.push_back(e.path().stem().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

INSTANTIATE_TEST_SUITE_P(Effects, OriginalChainTest, ::testing::ValuesIn(names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(OriginalChainNamesTest, EffectNamesMapToTheSeedsMaterialNames) {
    EXPECT_EQ(format::materialNameForEffect("BloomH"), "ColorBloomH");
    EXPECT_EQ(format::materialNameForEffect("CombineAdd8"), "ColorCombine8");
    EXPECT_EQ(format::materialNameForEffect("CombineAdd4"), "ColorCombine4");
    EXPECT_EQ(format::materialNameForEffect("CombineMultiplicate"), "ColorCombineMul");
    EXPECT_EQ(format::materialNameForEffect("ColorFilter"), "ColorFilter");
    EXPECT_EQ(format::materialNameForEffect("Down4"), "ColorDown4");
}

} // namespace
} // namespace ppfx::test
