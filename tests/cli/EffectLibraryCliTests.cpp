// The whole effect library through the command line, as a new user meets it: every effect applies to the
// shipped 8-bit photo and to the shipped EXR without an error and writes a finite image of the input's size.
#include "CliSupport.h"

#include <cmath>

namespace ppfx::test {
namespace {

class EffectApplyTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EffectApplyTest, AppliesToThePhotoAndToTheExr) {
    const fs::path dir = scratchDir("effect-" + GetParam());
    for (const char* input : {"sample.png", "sample-hdr.exr"}) {
        const fs::path in = testDataDir() / input;
        const fs::path out = dir / (std::string(input) + ".out" +
                                    (std::string(input).find(".exr") != std::string::npos ? ".exr" : ".png"));
        const std::vector<std::string> args = {"apply",  effect(GetParam() + ".pp").string(),
                                               "-i",     in.string(),
                                               "-o",     out.string(),
                                               "--time", "0.5",
                                               "-q"};
        const ProcessResult r = runPpfx(args);
        ASSERT_EQ(r.exitCode, 0) << describe(args, r);
        EXPECT_EQ(r.err, "") << describe(args, r); // not even a warning
        auto img = readTestImage(out);
        ASSERT_TRUE(img);
        EXPECT_EQ(img->width, 768);
        EXPECT_EQ(img->height, 512);
        long nonFinite = 0;
        for (int y = 0; y < img->height; y += 3) {
            for (int x = 0; x < img->width; x += 3) {
                for (int c = 0; c < img->channels; ++c) {
                    nonFinite += std::isfinite(img->sample(x, y, c)) ? 0 : 1;
                }
            }
        }
        EXPECT_EQ(nonFinite, 0) << GetParam() << " on " << input;
    }
}

std::vector<std::string> effectNames() {
    std::vector<std::string> out;
    for (const std::string& f : listDir(sourceDir() / "effects")) {
        if (fs::path(f).extension() == ".pp") {
            out.push_back(fs::path(f).stem().string());
        }
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Library, EffectApplyTest, ::testing::ValuesIn(effectNames()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(EffectLibraryTest, HasTheThirtyNineEffectsTheSeedsExampleAndEndHDR) {
    EXPECT_EQ(effectNames().size(), 41u);
}

} // namespace
} // namespace ppfx::test

#include <nlohmann/json.hpp>

namespace ppfx::test {
namespace {

// explain shows a chain's special class with its attributes, and what a --set on an attribute does to the
// plan.
TEST(EffectLibraryTest, ExplainShowsTheClassAndItsAttributePushes) {
    const std::vector<std::string> args = {
        "explain", effect("Bloom.pp").string(),    "--size", "64x48", "--json",
        "--set",   "PostProcessBloom.Strength=4,2"};
    const ProcessResult r = runPpfx(args);
    ASSERT_EQ(r.exitCode, 0) << describe(args, r);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["classes"].size(), 1u);
    EXPECT_EQ(j["classes"][0]["class"], "PostProcessBloom");
    EXPECT_EQ(j["classes"][0]["attributes"]["Strength"], nlohmann::json::array({4.0, 2.0}));
    EXPECT_EQ(j["steps"][0]["target"]["width"], 16);  // 64 / 4
    EXPECT_EQ(j["steps"][0]["target"]["height"], 24); // 48 / 2
    EXPECT_EQ(j["output"]["width"], 64);
    EXPECT_EQ(j["output"]["height"], 48);
}

} // namespace
} // namespace ppfx::test
