// --max-gpu-memory's sizes (gpu::parseByteSize): units in powers of 1024, and everything else refused.
#include "gpu/MemoryBudget.h"

#include <gtest/gtest.h>

namespace {

using ppfx::gpu::parseByteSize;

TEST(MemoryBudgetTest, SizesWithUnits) {
    EXPECT_EQ(parseByteSize("65536"), 65536u);
    EXPECT_EQ(parseByteSize("1K"), 1024u);
    EXPECT_EQ(parseByteSize("512M"), 512u << 20);
    EXPECT_EQ(parseByteSize("512m"), 512u << 20);
    EXPECT_EQ(parseByteSize("4G"), std::size_t{4} << 30);
    EXPECT_EQ(parseByteSize("4GiB"), std::size_t{4} << 30);
    EXPECT_EQ(parseByteSize("1.5G"), std::size_t{3} << 29);
    EXPECT_EQ(parseByteSize("2T"), std::size_t{2} << 40);
    EXPECT_EQ(parseByteSize("100MB"), 100u << 20);
}

TEST(MemoryBudgetTest, EverythingElseIsRefused) {
    for (const char* bad : {"", "M", "lots", "0", "-4G", "4X", "4GG", "nan", "inf", "1e30", "0.1", "4 G"}) {
        EXPECT_FALSE(parseByteSize(bad).has_value()) << bad;
    }
}

} // namespace
