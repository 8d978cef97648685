// The first materials against their float64 CPU references, in each TextureFormat (tolerances: tests/data/
// tolerances/). Later families have their own files built on ReferenceCheck.h.
#include "ReferenceCheck.h"

#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

struct Case {
    std::string material;
    std::string format;
    std::string className;
};

class ReferenceGLTest : public ::testing::TestWithParam<Case> {};

TEST_P(ReferenceGLTest, MatchesFloat64Reference) {
    ReferenceCase rc;
    rc.material = GetParam().material;
    rc.format = GetParam().format;
    rc.className = GetParam().className;
    EXPECT_EQ(checkAgainstReference(rc).failures, 0);
}

std::vector<Case> allCases() {
    std::vector<Case> out;
    for (const std::string& f : allFormats()) {
        for (const char* m : {"ColorInverse", "ColorMonochrome", "ColorSepia", "ColorEdgeDetect"}) {
            out.push_back({m, f, ""});
        }
        out.push_back({"ColorOldFilm", f, "PostProcessOldFilm"});
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Materials, ReferenceGLTest, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& i) {
                             return i.param.material + "_" + i.param.format;
                         });

// A parameter sweep: the reference holds for other values than the defaults too.
TEST(ReferenceSweepGLTest, SepiaAcrossDesatAndToned) {
    for (const char* desat : {"0", "0.3", "1"}) {
        for (const char* toned : {"0", "0.6", "1"}) {
            ReferenceCase rc;
            rc.material = "ColorSepia";
            rc.format = "R32G32B32A32F";
            rc.overrides = {std::string("<Float Name=\"Desat\">") + desat + "</Float>",
                            std::string("<Float Name=\"Toned\">") + toned + "</Float>",
                            "<Float Name=\"EffectWeight\">0.7</Float>"};
            EXPECT_EQ(checkAgainstReference(rc).failures, 0) << "Desat " << desat << " Toned " << toned;
        }
    }
}

TEST(ReferenceSweepGLTest, EdgeDetectAcrossKernelsAndNegativeLuminance) {
    for (const char* k : {"0 1", "2 0", "-3 -1"}) {
        for (const char* lum : {"0.2125 0.7154 0.0721", "-0.2125 -0.7154 -0.0721"}) {
            ReferenceCase rc;
            rc.material = "ColorEdgeDetect";
            rc.format = "R8G8B8";
            rc.overrides = {std::string("<Float2 Name=\"PixelKernel[0]\">") + k + "</Float2>",
                            std::string("<Float3 Name=\"LuminanceConvert\">") + lum + "</Float3>"};
            EXPECT_EQ(checkAgainstReference(rc).failures, 0) << "kernel " << k << " L " << lum;
        }
    }
}

TEST(ReferenceSweepGLTest, OldFilmAcrossTime) {
    for (double t : {0.0, 0.37, 2.5, 11.0, 400.0}) {
        ReferenceCase rc;
        rc.material = "ColorOldFilm";
        rc.className = "PostProcessOldFilm";
        rc.format = "R8G8B8";
        rc.width = 64;
        rc.height = 40;
        rc.time.time = t;
        EXPECT_EQ(checkAgainstReference(rc).failures, 0) << "t = " << t;
    }
}

} // namespace
} // namespace ppfx::test

namespace ppfx::test {
namespace {

TEST(ReferenceSweepGLTest, InverseAcrossEffectWeight) {
    for (const char* w : {"0", "0.25", "1", "1.5", "-0.5"}) {
        for (const char* f : {"R8G8B8", "R32G32B32A32F"}) {
            ReferenceCase rc;
            rc.material = "ColorInverse";
            rc.format = f;
            rc.overrides = {std::string("<Float Name=\"EffectWeight\">") + w + "</Float>"};
            EXPECT_EQ(checkAgainstReference(rc).failures, 0) << "EffectWeight " << w << " " << f;
        }
    }
}

TEST(ReferenceSweepGLTest, MonochromeAcrossLuminanceWeights) {
    for (const char* l : {"0.2125 0.7154 0.0721", "1 0 0", "0.333 0.333 0.333", "-1 2 0.5"}) {
        ReferenceCase rc;
        rc.material = "ColorMonochrome";
        rc.format = "R16G16B16A16F";
        rc.overrides = {std::string("<Float3 Name=\"LuminanceConvert\">") + l + "</Float3>",
                        "<Float Name=\"EffectWeight\">0.8</Float>"};
        EXPECT_EQ(checkAgainstReference(rc).failures, 0) << "L " << l;
    }
}

} // namespace
} // namespace ppfx::test
