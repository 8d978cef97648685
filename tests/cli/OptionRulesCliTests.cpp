// Options that several programs share behave the same in each (docs/cli.md, "Common options"): a bad --size
// is PPR008 with the same words and exit 1 in ppfx explain, render and accuracy and in ppfx-view, and
// `ppfx apply --time` with `--frame` is a usage error rather than one of them silently winning. Nothing here
// needs a GL context: the size is read before any.
#include "CliSupport.h"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using namespace ppfx::test;

ProcessResult runViewer(const std::vector<std::string>& args) {
    ProcessOptions po;
    po.timeoutSeconds = 60.0;
    // No display: the options are read, and refused, before a window is opened.
    po.extraEnvironment = {"DISPLAY=", "WAYLAND_DISPLAY="};
    return runProcess(PPFX_VIEWER, args, po);
}

// The stderr line that carries PPR008, or "" when there is none.
std::string ppr008Line(const std::string& err) {
    const std::size_t at = err.find("error[PPR008]");
    if (at == std::string::npos) {
        return {};
    }
    const std::size_t begin = err.rfind('\n', at);
    const std::size_t from = begin == std::string::npos ? 0 : begin + 1;
    return err.substr(from, err.find('\n', at) - from);
}

const std::vector<std::string> kBadSizes = {"10x",   "x10",  "0x10",  "10x10x", "10x0",          "10",
                                            "10y10", "-4x4", "+4x4",  " 4x4",   "4x 4",          "4x4 ",
                                            "",      "x",    "4.5x4", "4x4x4",  "99999999999x1", "0x0"};

// Each program's command line with the given --size; none of them gets as far as reading its files.
std::vector<std::vector<std::string>> ppfxCommands(const std::string& size, const fs::path& dir) {
    const std::string chain = effect("Inverse.pp").string();
    const std::string scene = (dir / "scene.gltf").string();
    const std::string out = (dir / "out.png").string();
    return {
        {"explain", chain, "--no-gpu", "--size", size},
        {"explain", chain, "--size", size},
        {"render", scene, "-o", out, "--size", size},
        {"render", scene, "--plan-only", "--size", size},
        {"accuracy", "--inputs", "ramp", "--effect", "Inverse", "--csv", (dir / "a.csv").string(), "--size",
         size},
    };
}

TEST(SizeOptionTest, EveryPpfxCommandRefusesABadSizeAlike) {
    const fs::path dir = scratchDir("size-option");
    for (const std::string& size : kBadSizes) {
        const std::string expected =
            "--size: error[PPR008]: expected WIDTHxHEIGHT, two positive whole numbers "
            "such as 1920x1080, got '" +
            size + "'";
        for (const std::vector<std::string>& args : ppfxCommands(size, dir)) {
            const ProcessResult r = runPpfx(args);
            EXPECT_EQ(r.exitCode, 1) << describe(args, r);
            EXPECT_EQ(ppr008Line(r.err), expected) << describe(args, r);
        }
        EXPECT_TRUE(listDir(dir).empty()) << "written for --size '" << size << "'";
    }
}

TEST(SizeOptionTest, TheViewerRefusesABadSizeAsPpfxDoes) {
    const std::string chain = effect("Inverse.pp").string();
    for (const char* size : {"10x", "x10", "0x10", "10x10x"}) {
        const std::vector<std::string> explain = {"explain", chain, "--no-gpu", "--size", size};
        const std::string expected = ppr008Line(runPpfx(explain).err);
        ASSERT_FALSE(expected.empty()) << "ppfx explain took --size '" << size << "'";
        const std::vector<std::string> args = {"scene.gltf", "--size", size};
        const ProcessResult r = runViewer(args);
        EXPECT_EQ(r.exitCode, 1) << commandLine(PPFX_VIEWER, args) << "\n" << r.err;
        EXPECT_EQ(ppr008Line(r.err), expected) << commandLine(PPFX_VIEWER, args) << "\n" << r.err;
    }
}

TEST(SizeOptionTest, AGoodSizeIsTaken) {
    const std::string chain = effect("Inverse.pp").string();
    for (const char* size : {"64x32", "64X32", "1x1", "007x5"}) {
        const std::vector<std::string> args = {"explain", chain, "--no-gpu", "--json", "--size", size};
        const ProcessResult r = runPpfx(args);
        EXPECT_EQ(r.exitCode, 0) << describe(args, r);
        EXPECT_EQ(ppr008Line(r.err), "") << describe(args, r);
    }
    const std::vector<std::string> args = {"explain", chain, "--no-gpu", "--json", "--size", "007x5"};
    EXPECT_NE(runPpfx(args).out.find("\"width\": 7"), std::string::npos);
}

// A size that is well formed but larger than a GPU takes is another error, PPR006, and still exit 1.
TEST(SizeOptionTest, AccuracyRefusesAWorkingSizeNoGpuMustTake) {
    const fs::path dir = scratchDir("size-option-large");
    const std::vector<std::string> args = {
        "accuracy", "--inputs", "ramp", "--effect", "Inverse", "--csv", (dir / "a.csv").string(),
        "--size",   "16385x8"};
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 1) << describe(args, r);
    EXPECT_NE(r.err.find("--size: error[PPR006]"), std::string::npos) << describe(args, r);
    EXPECT_TRUE(listDir(dir).empty());
}

// Render's -o is required unless --plan-only, which the option parser cannot say: a diagnostic, exit 1.
TEST(RenderOutputTest, AMissingOutputIsPPR008) {
    const std::vector<std::string> args = {"render", "scene.gltf", "--size", "8x8"};
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 1) << describe(args, r);
    EXPECT_NE(r.err.find("-o: error[PPR008]: an output file is required"), std::string::npos)
        << describe(args, r);
}

TEST(TimeFrameTest, TimeWithFrameIsAUsageError) {
    const fs::path dir = scratchDir("time-frame");
    const fs::path out = dir / "out.png";
    for (const std::vector<std::string>& clock : std::vector<std::vector<std::string>>{
             {"--time", "1.5", "--frame", "3"}, {"--frame", "3", "--time", "1.5"}}) {
        std::vector<std::string> args = {"apply", effect("Inverse.pp").string(),
                                         "-i",    (testDataDir() / "sample.png").string(),
                                         "-o",    out.string()};
        args.insert(args.end(), clock.begin(), clock.end());
        const ProcessResult r = runPpfx(args);
        EXPECT_EQ(r.exitCode, 2) << describe(args, r);
        EXPECT_TRUE(r.err.find("--time excludes --frame") != std::string::npos ||
                    r.err.find("--frame excludes --time") != std::string::npos)
            << describe(args, r);
        EXPECT_FALSE(fs::exists(out)) << describe(args, r);
    }
}

} // namespace
