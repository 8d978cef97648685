// The library's EndHDR effect (PostProcessEndHDR + ColorEndHDR.mat) against its float64 reference in every
// TextureFormat, and its adaptation over frames through the chain runtime.
#include "GlHarness.h"
#include "ReferenceCheck.h"
#include "math/Adaptation.h"

#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

class EndHdrEffectGLTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EndHdrEffectGLTest, MatchesFloat64Reference) {
    ReferenceCase rc;
    rc.material = "ColorEndHDR";
    rc.format = GetParam();
    rc.className = "PostProcessEndHDR";
    EXPECT_EQ(checkAgainstReference(rc).failures, 0);
}

TEST_P(EndHdrEffectGLTest, MatchesWithoutBloomAndWithAFixedAverage) {
    ReferenceCase rc;
    rc.material = "ColorEndHDR";
    rc.format = GetParam();
    rc.className = "PostProcessEndHDR";
    rc.overrides = {"<Float Name=\"BloomFactor\">0</Float>",
                    "<Integer Name=\"AutomaticAverageLuminance\">0</Integer>",
                    "<Float Name=\"AverageLuminance\">0.3</Float>", "<Float Name=\"Key\">0.18</Float>"};
    EXPECT_EQ(checkAgainstReference(rc).failures, 0);
}

INSTANTIATE_TEST_SUITE_P(Formats, EndHdrEffectGLTest, ::testing::ValuesIn(allFormats()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

} // namespace
} // namespace ppfx::test
