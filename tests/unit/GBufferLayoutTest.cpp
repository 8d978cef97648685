// The GBuffer description of the seed's table 2.1.
#include "renderer/GBufferLayout.h"

#include <gtest/gtest.h>
#include <set>

namespace ppfx::test {
namespace {

TEST(GBufferLayoutTest, TheEightViewsCoverEveryUsedChannelOnce) {
    std::set<std::pair<int, int>> seen;
    for (const deferred::GBufferView& v : deferred::gbufferViews()) {
        for (int c = v.firstComponent; c < v.firstComponent + v.componentCount; ++c) {
            EXPECT_TRUE(seen.insert({v.target, c}).second) << v.name << " overlaps another view";
        }
    }
    EXPECT_EQ(seen.size(), 15u); // table 2.1 leaves RT1.a unused
    EXPECT_EQ(seen.count({1, 3}), 0u);
    EXPECT_EQ(deferred::gbufferViews().size(), 8u);
    ASSERT_NE(deferred::findGBufferView("Depth"), nullptr);
    EXPECT_EQ(deferred::findGBufferView("Depth")->target, 1);
    EXPECT_EQ(deferred::findGBufferView("Depth")->firstComponent, 2);
    EXPECT_EQ(deferred::findGBufferView("depth"), nullptr); // names are exact
}

TEST(GBufferLayoutTest, PrecisionNamesAndMemory) {
    EXPECT_EQ(deferred::gbufferPrecisionFromName("FP16"), deferred::GBufferPrecision::Half);
    EXPECT_EQ(deferred::gbufferPrecisionFromName("FP32"), deferred::GBufferPrecision::Float);
    EXPECT_FALSE(deferred::gbufferPrecisionFromName("fp16"));
    EXPECT_EQ(deferred::gbufferBytes(1920, 1080, deferred::GBufferPrecision::Half), 1920u * 1080u * 36u);
    EXPECT_EQ(deferred::gbufferBytes(1, 1, deferred::GBufferPrecision::Float), 68u);
}

} // namespace
} // namespace ppfx::test
