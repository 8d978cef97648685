// End-to-end tests of the ppfx command that never need a GL context: usage errors, `ppfx check` without
// --compile, `ppfx explain --no-gpu`, and what apply does when there is no GPU at all (the tests that need
// that hide every EGL vendor from the child process).
#include "CliSupport.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <regex>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::test;

// libglvnd finds no EGL implementation with this: the child has no GPU and no software rasterizer either.
const std::vector<std::string> kNoEgl = {"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/ppfx-no-egl.json",
                                         "__EGL_VENDOR_LIBRARY_DIRS=/nonexistent/ppfx-no-egl"};

// ---------------------------------------------------------------------------------------------------------------
// Usage

TEST(UsageTest, NoArgumentsIsAUsageError) {
    const ProcessResult r = runPpfx({});
    EXPECT_EQ(r.exitCode, 2) << describe({}, r);
    EXPECT_FALSE((r.out + r.err).empty()) << "a usage error should say something";
}

TEST(UsageTest, HelpExitsZero) {
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"--help"}, {"apply", "--help"}, {"check", "--help"}, {"explain", "--help"}}) {
        const ProcessResult r = runPpfx(args);
        EXPECT_EQ(r.exitCode, 0) << describe(args, r);
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << describe(args, r);
    }
    const ProcessResult apply = runPpfx({"apply", "--help"});
    for (const char* option :
         {"--input", "--output", "--set", "--time", "--frame", "--fps", "--seed", "--depth"}) {
        EXPECT_NE(apply.out.find(option), std::string::npos) << option << " missing from apply --help";
    }
}

TEST(UsageTest, BadCommandLinesAreUsageErrors) {
    const std::string chain = (sourceDir() / "effects" / "Inverse.pp").string();
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"no-such-command"},
             {"apply", chain},                           // no -i / -o
             {"apply", "-i", "in.png", "-o", "out.png"}, // no chain
             {"apply", chain, "-i", "in.png", "-o", "out.png", "--depth", "12"},
             {"apply", chain, "-i", "in.png", "-o", "out.png", "--fps", "0"},
             {"apply", chain, "-i", "in.png", "-o", "out.png", "--frame", "-1"},
             {"apply", chain, "-i", "in.png", "-o", "out.png", "--no-such-option"},
             {"check"},
             {"explain", chain, "--egl", "nonsense"}}) {
        const ProcessResult r = runPpfx(args);
        EXPECT_EQ(r.exitCode, 2) << describe(args, r);
    }
}

// A bad size is a diagnostic like any error in the inputs, exit 1 (tests/cli/OptionRulesCliTests.cpp has the
// rule in every command).
TEST(UsageTest, BadExplainSizeIsPPR008) {
    const std::string chain = (sourceDir() / "effects" / "Inverse.pp").string();
    for (const char* size : {"64", "64x", "x32", "0x32", "64y32", "-4x4"}) {
        const std::vector<std::string> args = {"explain", chain, "--size", size, "--no-gpu"};
        const ProcessResult r = runPpfx(args);
        EXPECT_EQ(r.exitCode, 1) << describe(args, r);
        EXPECT_NE(r.err.find("PPR008"), std::string::npos) << describe(args, r);
    }
}

// ---------------------------------------------------------------------------------------------------------------
// ppfx check on the shipped files: a corpus test

std::vector<std::string> globFiles(const fs::path& root, const std::string& ext, bool recursive) {
    std::vector<std::string> files;
    if (recursive) {
        for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
            if (e.is_regular_file() && e.path().extension() == ext) {
                files.push_back(e.path().string());
            }
        }
    } else {
        for (const fs::directory_entry& e : fs::directory_iterator(root)) {
            if (e.is_regular_file() && e.path().extension() == ext) {
                files.push_back(e.path().string());
            }
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(CheckTest, EveryShippedChainIsClean) {
    const std::vector<std::string> files = globFiles(sourceDir() / "effects", ".pp", false);
    ASSERT_GE(files.size(), 7u);
    for (const std::string& f : files) {
        const std::vector<std::string> args = {"check", f};
        const ProcessResult r = runPpfx(args);
        EXPECT_EQ(r.exitCode, 0) << describe(args, r);
        EXPECT_EQ(r.err.find("error["), std::string::npos) << describe(args, r);
        // No warning either, the precision advice included: no shipped chain amplifies an 8-bit intermediate
        // into bands (Bloom, Glow and EdgeGlow come closest, at 1.1 to 1.2 steps).
        EXPECT_EQ(r.err.find("warning["), std::string::npos) << describe(args, r);
    }
}

// The precision advice (PPC030): an 8-bit intermediate whose steps a later pass amplifies is reported at that
// pass, with the measured cost; the same passes in a float chain, or a pass that does not amplify, are not.
TEST(CheckTest, PrecisionAdviceWarnsWhereAnEightBitIntermediateWillBand) {
    const fs::path dir = scratchDir("check-precision");
    auto chain = [&](const std::string& name, const std::string& format, const std::string& second,
                     const std::string& weight = "3") {
        return writeFile(dir / name, "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n"
                                     "  <General TextureFormat=\"" +
                                         format +
                                         "\" />\n"
                                         "  <Pass Material=\"PostProcess/ColorMonochrome.mat\" />\n"
                                         "  <Pass Material=\"PostProcess/" +
                                         second +
                                         ".mat\">\n"
                                         "    <Float Name=\"EffectWeight\">" +
                                         weight +
                                         "</Float>\n"
                                         "  </Pass>\n"
                                         "</PostProcess>\n")
            .string();
    };
    const std::string sharp = chain("sharp.pp", "R8G8B8", "ColorLaplaceSharpen");
    const std::vector<std::string> args = {"check", sharp};
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 0) << describe(args, r); // advice, not an error
    EXPECT_NE(r.err.find("sharp.pp:5:3: warning[PPC030]"), std::string::npos) << describe(args, r);
    EXPECT_NE(
        r.err.find("ColorLaplaceSharpen amplifies the 8-bit steps of ColorMonochrome's target (line 4)"),
        std::string::npos)
        << describe(args, r);
    // The measured numbers: Laplace sharpening with weight 3 turns half-step rounding into several steps; a
    // half-float intermediate costs under one.
    std::smatch m;
    const std::regex numbers(R"(up to ([0-9.]+) 8-bit steps at the output \(([0-9.]+) with a half-float)");
    ASSERT_TRUE(std::regex_search(r.err, m, numbers)) << r.err;
    EXPECT_GT(std::stod(m[1].str()), 2.0);
    EXPECT_LT(std::stod(m[2].str()), 1.0);
    EXPECT_EQ(r.err.find("warning[", r.err.find("warning[") + 1), std::string::npos) << "one warning only";

    // Quiet: a float chain; Sepia at EffectWeight 1 (at 3 it extrapolates, a gain too, and is reported at 1.6
    // steps); the switch.
    for (const std::vector<std::string>& quiet :
         {std::vector<std::string>{"check", chain("float.pp", "R16G16B16A16F", "ColorLaplaceSharpen")},
          std::vector<std::string>{"check", chain("mild.pp", "R8G8B8", "ColorSepia", "1")},
          std::vector<std::string>{"check", sharp, "--no-precision"}}) {
        const ProcessResult q = runPpfx(quiet);
        EXPECT_EQ(q.exitCode, 0) << describe(quiet, q);
        EXPECT_EQ(q.err.find("PPC030"), std::string::npos) << describe(quiet, q);
    }
}

TEST(CheckTest, EveryShippedMaterialIsClean) {
    const std::vector<std::string> files = globFiles(sourceDir() / "materials", ".mat", true);
    ASSERT_GE(files.size(), 5u);
    std::vector<std::string> args = {"check"};
    args.insert(args.end(), files.begin(), files.end());
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 0) << describe(args, r);
    EXPECT_EQ(r.err.find("error["), std::string::npos) << describe(args, r);
}

int countOf(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) {
        ++n;
    }
    return n;
}

TEST(CheckTest, EveryProblemOfAFileAtOnce) {
    const fs::path dir = scratchDir("cli-check-all-at-once");
    const fs::path chain =
        writeFile(dir / "three.pp", "<?xml version=\"1.0\"?>\n"
                                    "<PostProcess Version=\"1\">\n"
                                    "  <General TextureFormat=\"RGB8\" />\n"
                                    "  <Pass />\n"
                                    "  <Stage Material=\"PostProcess/ColorInverse.mat\" />\n"
                                    "</PostProcess>\n");
    const std::vector<std::string> args = {"check", chain.string()};
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 1) << describe(args, r);
    const std::string f = chain.string();
    EXPECT_NE(r.err.find(f + ":3:12: error[PPC006]"), std::string::npos) << describe(args, r);
    EXPECT_NE(r.err.find(f + ":4:3: error[PPC008]"), std::string::npos) << describe(args, r);
    EXPECT_NE(r.err.find(f + ":5:3: error[PPC009]"), std::string::npos) << describe(args, r);
    EXPECT_EQ(countOf(r.err, ": error["), 3) << describe(args, r);
    EXPECT_NE(r.err.find("3 error(s)"), std::string::npos) << describe(args, r);
}

TEST(CheckTest, ProblemsOfSeveralFilesAtOnce) {
    const fs::path dir = scratchDir("cli-check-several");
    const fs::path chain = writeFile(dir / "bad.pp", "<?xml version=\"1.0\"?>\n"
                                                     "<PostProcess Version=\"2\">\n"
                                                     "  <Pass Material=\"PostProcess/ColorInverse.mat\" />\n"
                                                     "</PostProcess>\n");
    const fs::path mat = writeFile(dir / "bad.mat", "<?xml version=\"1.0\"?>\n"
                                                    "<Material Version=\"1\">\n"
                                                    "  <Shader Fragment=\"no-such.frag\" />\n"
                                                    "  <Float Name=\"EffectWeight\">one</Float>\n"
                                                    "</Material>\n");
    const std::vector<std::string> args = {"check", chain.string(),
                                           (sourceDir() / "effects" / "Inverse.pp").string(), mat.string()};
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 1) << describe(args, r);
    EXPECT_NE(r.err.find(chain.string() + ":2:14: error[PPV003]"), std::string::npos) << describe(args, r);
    EXPECT_NE(r.err.find(mat.string() + ":3:11: error[PPM012]"), std::string::npos) << describe(args, r);
    EXPECT_NE(r.err.find(mat.string() + ":4:30: error[PPM006]"), std::string::npos) << describe(args, r);
}

TEST(CheckTest, MalformedXmlNamesTheLine) {
    const fs::path dir = scratchDir("cli-check-xml");
    const fs::path chain =
        writeFile(dir / "bad.pp", "<?xml version=\"1.0\"?>\n"
                                  "<PostProcess Version=\"1\">\n"
                                  "  <General TextureFormat=\"R8G8B8\" />\n"
                                  "  <Pass Material=\"PostProcess/ColorInverse.mat\"></Pas>\n"
                                  "</PostProcess>\n");
    const std::vector<std::string> args = {"check", chain.string()};
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 1) << describe(args, r);
    EXPECT_TRUE(std::regex_search(
        r.err, std::regex(std::regex_replace(chain.string(), std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                          R"(:4:\d+: error\[PPX001\])")))
        << describe(args, r);
}

TEST(CheckTest, MissingFileAndUnknownFileType) {
    const fs::path dir = scratchDir("cli-check-missing");
    const fs::path missing = dir / "no-such.pp";
    const fs::path other = writeFile(dir / "notes.txt", "hello\n");
    const std::vector<std::string> args = {"check", missing.string(), other.string()};
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 1) << describe(args, r);
    EXPECT_NE(r.err.find(missing.string()), std::string::npos) << describe(args, r);
    EXPECT_NE(r.err.find("error[PPR009]"), std::string::npos) << describe(args, r);
}

// ---------------------------------------------------------------------------------------------------------------
// Without a GPU

TEST(NoGpuTest, ExplainNoGpuPlansWithoutAContext) {
    const std::vector<std::string> args = {"explain", (sourceDir() / "effects" / "EdgeDetect.pp").string(),
                                           "--size",  "64x32",
                                           "--json",  "--no-gpu"};
    const ProcessResult r = runPpfx(args, kNoEgl);
    ASSERT_EQ(r.exitCode, 0) << describe(args, r);
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << describe(args, r);
    EXPECT_TRUE(j["gpu"].is_null());
    ASSERT_EQ(j["steps"].size(), 1u);
    EXPECT_EQ(j["steps"][0]["target"]["width"], 64);
    EXPECT_EQ(j["steps"][0]["target"]["height"], 32);
    EXPECT_EQ(j["steps"][0]["target"]["format"], "R8G8B8");
    EXPECT_EQ(j["output"]["width"], 64);
    // Text form too.
    const ProcessResult text =
        runPpfx({"explain", (sourceDir() / "effects" / "SeedExample.pp").string(), "--no-gpu"}, kNoEgl);
    EXPECT_EQ(text.exitCode, 0) << text.err;
    EXPECT_NE(text.out.find("ColorOldFilm"), std::string::npos) << text.out;
}

TEST(NoGpuTest, CommandsThatNeedTheGpuExitThree) {
    const fs::path dir = scratchDir("cli-no-gpu");
    const fs::path in = dir / "in.png";
    ASSERT_TRUE(writeTestImage(in, 4, 4, 3, image::PixelType::U8, image::Encoding::Srgb,
                               [](int x, int y, int c) { return (x + y + c) / 10.0f; }));
    const fs::path out = dir / "out.png";
    const std::string chain = (sourceDir() / "effects" / "Inverse.pp").string();
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{"apply", chain, "-i", in.string(), "-o", out.string()},
                                               {"explain", chain, "--size", "8x8"},
                                               {"check", "--compile", chain}}) {
        const ProcessResult r = runPpfx(args, kNoEgl);
        EXPECT_EQ(r.exitCode, 3) << describe(args, r);
        EXPECT_NE(r.err.find("error[PPG"), std::string::npos) << describe(args, r);
    }
    EXPECT_FALSE(fs::exists(out));
    // Plain check needs no GPU.
    const ProcessResult check = runPpfx({"check", chain}, kNoEgl);
    EXPECT_EQ(check.exitCode, 0) << check.err;
}

// ---------------------------------------------------------------------------------------------------------------
// Start-up: OpenImageIO (about 260 shared libraries in Debian's build) is not loaded unless a file needs it

// A Radiance HDR file of 2x1 pixels, written by hand (flat RGBE, no run-length encoding below 8 pixels).
fs::path writeTinyHdr(const fs::path& path) {
    std::string bytes = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n";
    bytes += std::string("\x80\x40\x20\x81\x80\x80\x80\x80", 8); // (1, 0.5, 0.25) and (0.5, 0.5, 0.5)
    return writeFile(path, bytes);
}

TEST(CliStartupTest, PpfxDoesNotLoadOpenImageIO) {
    // The dynamic loader lists every library it loads, direct or not, with LD_DEBUG=libs.
    const std::vector<std::string> args = {"check", (sourceDir() / "effects" / "Inverse.pp").string()};
    const ProcessResult r = runPpfx(args, {"LD_DEBUG=libs"});
    ASSERT_EQ(r.exitCode, 0) << describe(args, r);
    ASSERT_NE(r.err.find("libc.so"), std::string::npos) << "LD_DEBUG had no effect:\n" << r.err;
    EXPECT_EQ(r.err.find("OpenImageIO"), std::string::npos) << r.err;
    // The module sits next to the binary, where ppfx looks for it first.
    EXPECT_TRUE(fs::exists(ppfxBinary().parent_path() / "libppfx_oiio.so"));
}

TEST(CliStartupTest, PngInputsNeedNoModule) {
    const fs::path dir = scratchDir("cli-no-module-png");
    const fs::path in = dir / "in.png";
    ASSERT_TRUE(writeTestImage(in, 6, 4, 3, image::PixelType::U8, image::Encoding::Srgb,
                               [](int x, int y, int c) { return (x + y + c) / 12.0f; }));
    const std::vector<std::string> args = {"explain", (sourceDir() / "effects" / "Inverse.pp").string(), "-i",
                                           in.string(), "--no-gpu"};
    const ProcessResult r = runPpfx(args, {"PPFX_OIIO_MODULE=/nonexistent/libppfx_oiio.so", "LD_DEBUG=libs"});
    EXPECT_EQ(r.exitCode, 0) << describe(args, r);
    EXPECT_EQ(r.err.find("OpenImageIO"), std::string::npos);
}

TEST(CliStartupTest, RadianceFilesLoadTheModule) {
    const fs::path dir = scratchDir("cli-module-hdr");
    const fs::path in = writeTinyHdr(dir / "in.hdr");
    const std::vector<std::string> args = {"explain", (sourceDir() / "effects" / "Inverse.pp").string(), "-i",
                                           in.string(), "--no-gpu"};
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 0) << describe(args, r);
}

TEST(CliStartupTest, MissingModuleIsPPI005NamingIt) {
    const fs::path dir = scratchDir("cli-no-module-hdr");
    const fs::path in = writeTinyHdr(dir / "in.hdr");
    const std::vector<std::string> args = {"explain", (sourceDir() / "effects" / "Inverse.pp").string(), "-i",
                                           in.string(), "--no-gpu"};
    const ProcessResult r = runPpfx(args, {"PPFX_OIIO_MODULE=/nonexistent/libppfx_oiio.so"});
    EXPECT_EQ(r.exitCode, 1) << describe(args, r);
    EXPECT_NE(r.err.find("error[PPI005]"), std::string::npos) << describe(args, r);
    EXPECT_NE(r.err.find("libppfx_oiio.so cannot be loaded"), std::string::npos) << describe(args, r);
    EXPECT_NE(r.err.find("/nonexistent/libppfx_oiio.so"), std::string::npos) << describe(args, r);
    // A file that is not a module of this build is named too.
    const fs::path fake = writeFile(dir / "libppfx_oiio.so", "not a shared library");
    const ProcessResult f = runPpfx(args, {"PPFX_OIIO_MODULE=" + fake.string()});
    EXPECT_EQ(f.exitCode, 1) << describe(args, f);
    EXPECT_NE(f.err.find("error[PPI005]"), std::string::npos) << describe(args, f);
    EXPECT_NE(f.err.find(fake.string()), std::string::npos) << describe(args, f);
}

} // namespace
