// `ppfx apply` on many images: a batch into a folder with one context and one compiled chain. Every good
// input is written exactly as a single-image run writes it, every bad one reported, and the exit code says
// "partial"; --shard splits a list deterministically; --skip-existing resumes; a bad list is refused before
// anything is read.
#include "CliSupport.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <set>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::test;

class BatchTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = scratchDir(std::string("batch-") + info->name());
        for (int i = 0; i < 5; ++i) {
            const fs::path p = dir_ / ("in" + std::to_string(i) + ".png");
            ASSERT_TRUE(writeTestImage(
                p, 24 + i, 16, 3, image::PixelType::U8, image::Encoding::Srgb, [i](int x, int y, int c) {
                    return static_cast<float>((x * 7 + y * 3 + c * 11 + i * 29) % 256) / 255.0f;
                }));
            inputs_.push_back(p);
        }
    }
    ProcessResult apply(std::vector<std::string> extra) {
        std::vector<std::string> args = {"apply", effect("Sepia.pp").string()};
        args.insert(args.end(), extra.begin(), extra.end());
        last_ = args;
        return runPpfx(args);
    }
    fs::path dir_;
    std::vector<fs::path> inputs_;
    std::vector<std::string> last_;
};

TEST_F(BatchTest, GoodInputsAreWrittenAsSingleRunsWriteThemAndABadOneMakesItPartial) {
    const fs::path bad = dir_ / "broken.png";
    writeFile(bad, "not a png");
    const fs::path out = dir_ / "out";
    const ProcessResult r = apply({"-i", inputs_[0].string(), "-i", bad.string(), "-i", inputs_[1].string(),
                                   "-i", inputs_[2].string(), "-o", out.string()});
    EXPECT_EQ(r.exitCode, 4) << describe(last_, r); // partial
    EXPECT_NE(r.err.find("broken.png: error[PPI002]"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("3 of 4 image(s) written, 1 failed"), std::string::npos) << r.err;
    EXPECT_EQ(listDir(out), (std::vector<std::string>{"in0.png", "in1.png", "in2.png"}));
    for (int i = 0; i < 3; ++i) {
        const fs::path single = dir_ / ("single" + std::to_string(i) + ".png");
        const ProcessResult s = apply({"-i", inputs_[i].string(), "-o", single.string()});
        ASSERT_EQ(s.exitCode, 0) << describe(last_, s);
        EXPECT_EQ(fileBytes(single), fileBytes(out / ("in" + std::to_string(i) + ".png"))) << i;
    }
    // Sizes differ from image to image (24..26 wide): each output has its own input's size.
    auto img = readTestImage(out / "in2.png");
    ASSERT_TRUE(img);
    EXPECT_EQ(img->width, 26);
    // All bad: an error, not partial.
    const ProcessResult allBad =
        apply({"-i", bad.string(), "-i", bad.string() + "x", "-o", (dir_ / "none").string()});
    EXPECT_EQ(allBad.exitCode, 1) << describe(last_, allBad);
    EXPECT_TRUE(listDir(dir_ / "none").empty());
}

TEST_F(BatchTest, ShardsSplitAListDeterministicallyAndTogetherCoverIt) {
    std::string list;
    for (const fs::path& p : inputs_) {
        list += p.filename().string() + "\n"; // relative to the list's folder
    }
    const fs::path listFile = writeFile(dir_ / "list.txt", "# five inputs\n" + list + "\n");
    std::set<std::string> seen;
    for (int k = 0; k < 3; ++k) {
        const fs::path out = dir_ / ("shard" + std::to_string(k));
        const ProcessResult r = apply({"--input-list", listFile.string(), "-o", out.string(), "--ext", ".jpg",
                                       "--shard", std::to_string(k) + "/3", "-q"});
        ASSERT_EQ(r.exitCode, 0) << describe(last_, r);
        const std::vector<std::string> names = listDir(out);
        // Shard k holds the list's entries k, k + 3, ...
        std::vector<std::string> expected;
        for (std::size_t i = static_cast<std::size_t>(k); i < inputs_.size(); i += 3) {
            expected.push_back(inputs_[i].stem().string() + ".jpg");
        }
        EXPECT_EQ(names, expected) << "shard " << k;
        for (const std::string& n : names) {
            EXPECT_TRUE(seen.insert(n).second) << n << " in two shards";
        }
    }
    EXPECT_EQ(seen.size(), inputs_.size());
}

TEST_F(BatchTest, SkipExistingResumesWithoutTouchingWhatIsThere) {
    const fs::path out = dir_ / "out";
    fs::create_directories(out);
    const fs::path done = writeFile(out / "in1.png", "an earlier run's output");
    const ProcessResult r = apply({"-i", inputs_[0].string(), "-i", inputs_[1].string(), "-i",
                                   inputs_[2].string(), "-o", out.string(), "--skip-existing"});
    ASSERT_EQ(r.exitCode, 0) << describe(last_, r);
    EXPECT_NE(r.err.find("skipped 1 input(s) whose output exists"), std::string::npos) << r.err;
    EXPECT_EQ(fileBytes(done), std::optional<std::string>("an earlier run's output"));
    EXPECT_EQ(listDir(out), (std::vector<std::string>{"in0.png", "in1.png", "in2.png"}));
}

TEST_F(BatchTest, BadListsAreRefusedBeforeAnythingIsRead) {
    const fs::path out = dir_ / "out";
    const fs::path aJpg = dir_ / "in0.jpg";
    writeFile(aJpg, "x");
    const fs::path file = writeFile(dir_ / "a-file", "x");
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"--input-list", (dir_ / "missing.txt").string(), "-o", out.string()}, "cannot read the input list"},
        {{"--input-list", writeFile(dir_ / "empty.txt", "# nothing\n\n").string(), "-o", out.string()},
         "no input images"},
        // in0.png and in0.jpg both become out/in0.png.
        {{"-i", inputs_[0].string(), "-i", aJpg.string(), "-o", out.string(), "--ext", "png"},
         "writes the same output as"},
        {{"-i", inputs_[0].string(), "-i", inputs_[1].string(), "-o", file.string()}, "must be a folder"},
        {{"-i", inputs_[0].string(), "-i", inputs_[1].string(), "-o", out.string(), "--shard", "3/3"},
         "bad --shard"},
        {{"-i", inputs_[0].string(), "-i", inputs_[1].string(), "-o", out.string(), "--shard", "1/0"},
         "bad --shard"},
        {{"-i", inputs_[0].string(), "-i", inputs_[1].string(), "-o", dir_.string(), "--ext", ".png"},
         "overwrite the input"},
    };
    for (const Case& c : cases) {
        const ProcessResult r = apply(c.args);
        EXPECT_EQ(r.exitCode, 1) << describe(last_, r);
        EXPECT_NE(r.err.find(c.message), std::string::npos) << describe(last_, r);
        EXPECT_FALSE(fs::exists(out)) << describe(last_, r);
    }
    EXPECT_EQ(fileBytes(inputs_[0]).has_value(), true);
}

} // namespace
