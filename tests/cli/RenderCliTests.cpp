// End-to-end tests of `ppfx render` on the project's own scenes (written by ppfx-make-scenes): outputs are
// written and finite, the plan report leaves out what a scene does not need, and bad input is rejected with
// one clear diagnostic and no output.
#include "CliSupport.h"
#include "image/ImageFile.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::test;

// The scene NAME written once per process into a scratch folder.
fs::path scene(const std::string& name) {
    static const fs::path dir = scratchDir("render-scenes");
    const fs::path p = dir / (name + ".gltf");
    if (!fs::exists(p)) {
        const ProcessResult r = runProcess(PPFX_MAKE_SCENES, {dir.string(), name});
        EXPECT_EQ(r.exitCode, 0) << r.err;
    }
    return p;
}

nlohmann::json planOf(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"render", "--plan-only", "--json", "--size", "320x180"};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 0) << describe(args, r);
    return nlohmann::json::parse(r.out, nullptr, false);
}

const nlohmann::json* passOf(const nlohmann::json& plan, const std::string& type) {
    for (const nlohmann::json& p : plan["passes"]) {
        if (p["type"] == type) {
            return &p;
        }
    }
    return nullptr;
}

bool hasTarget(const nlohmann::json& plan, const std::string& name) {
    for (const nlohmann::json& t : plan["sharedTargets"]) {
        if (t["name"] == name) {
            return true;
        }
    }
    return false;
}

TEST(RenderCliTest, TheRoomRendersWithItsHdrImageAndGBufferViews) {
    const fs::path dir = scratchDir("render-room");
    const fs::path out = dir / "room.png";
    const fs::path hdr = dir / "room.exr";
    const fs::path depth = dir / "depth.exr";
    const fs::path normals = dir / "normals.png";
    const std::vector<std::string> args = {"render",   scene("room").string(),
                                           "-o",       out.string(),
                                           "--hdr",    hdr.string(),
                                           "--aov",    "Depth=" + depth.string(),
                                           "--aov",    "Normals=" + normals.string(),
                                           "--size",   "160x90",
                                           "--explain"};
    const ProcessResult r = runPpfx(args);
    ASSERT_EQ(r.exitCode, 0) << describe(args, r);
    for (const fs::path& p : {out, hdr, depth, normals}) {
        ASSERT_TRUE(fs::exists(p)) << p;
    }
    const std::optional<image::Image> img = readTestImage(out);
    ASSERT_TRUE(img);
    EXPECT_EQ(img->width, 160);
    EXPECT_EQ(img->height, 90);
    double sum = 0.0;
    for (int y = 0; y < img->height; ++y) {
        for (int x = 0; x < img->width; ++x) {
            sum += img->sample(x, y, 0) + img->sample(x, y, 1) + img->sample(x, y, 2);
        }
    }
    EXPECT_GT(sum / (3.0 * 160 * 90), 0.05) << "the lit room should not be black";
    const std::optional<image::Image> h = readTestImage(hdr);
    ASSERT_TRUE(h);
    for (int y = 0; y < h->height; ++y) {
        for (int x = 0; x < h->width; ++x) {
            for (int c = 0; c < 3; ++c) {
                ASSERT_TRUE(std::isfinite(h->sample(x, y, c))) << x << "," << y;
                ASSERT_GE(h->sample(x, y, c), 0.0f);
            }
        }
    }
    // A closed room: every pixel has a surface, at a positive depth within the room.
    const std::optional<image::Image> d = readTestImage(depth);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->channels, 1);
    for (int y = 0; y < d->height; ++y) {
        for (int x = 0; x < d->width; ++x) {
            ASSERT_GT(d->sample(x, y, 0), 0.0f);
            ASSERT_LT(d->sample(x, y, 0), 30.0f);
        }
    }
    // The explain report names the passes run and their GPU times.
    EXPECT_NE(r.out.find("run   GBuffer"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("run   Lighting"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("run   Glow"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("log-average luminance"), std::string::npos) << r.out;
}

TEST(RenderCliTest, APlanLeavesOutWhatTheSceneDoesNotNeed) {
    const nlohmann::json dark = planOf({scene("no-lights").string()});
    ASSERT_TRUE(dark.is_object());
    const nlohmann::json* lighting = passOf(dark, "Lighting");
    ASSERT_NE(lighting, nullptr);
    EXPECT_FALSE((*lighting)["runs"].get<bool>());
    EXPECT_EQ((*lighting)["reason"], "the scene has no lights");
    EXPECT_FALSE((*passOf(dark, "Glow"))["runs"].get<bool>());
    EXPECT_FALSE((*passOf(dark, "GodRays"))["runs"].get<bool>());
    EXPECT_FALSE(hasTarget(dark, "GBuffer.RT2")) << "nobody reads the specular target without lights";
    EXPECT_FALSE(hasTarget(dark, "GBuffer.RT3")) << "nobody reads the self-illumination target";
    EXPECT_TRUE(hasTarget(dark, "GBuffer.RT1"));

    const nlohmann::json glow = planOf({scene("emissive-glow").string()});
    EXPECT_TRUE((*passOf(glow, "Lighting"))["runs"].get<bool>());
    EXPECT_TRUE((*passOf(glow, "Glow"))["runs"].get<bool>());
    EXPECT_TRUE((*passOf(glow, "GodRays"))["runs"].get<bool>());
    EXPECT_TRUE(hasTarget(glow, "GBuffer.RT3"));
    EXPECT_GT(glow["targetBytes"].get<double>(), dark["targetBytes"].get<double>());

    // A scene-renderer file that switches passes off: reported as disabled.
    const fs::path sr =
        writeFile(scratchDir("render-sr") / "off.sr",
                  "<SceneRenderer Version=\"1\"><Pass Type=\"GBuffer\"/>"
                  "<Pass Type=\"Lighting\" Enabled=\"false\"/><Pass Type=\"EndHDR\"/></SceneRenderer>");
    const nlohmann::json off = planOf({scene("emissive-glow").string(), "--sr", sr.string()});
    EXPECT_EQ((*passOf(off, "Lighting"))["reason"], "disabled in the scene-renderer file");
    EXPECT_EQ(passOf(off, "Glow"), nullptr) << "a pass the file does not name is not planned";
}

TEST(RenderCliTest, EyeAdaptationRunsOverFramesAndEveryFrameCanBeWritten) {
    const fs::path dir = scratchDir("render-frames");
    const std::string pattern = (dir / "frame-%02d.png").string();
    const std::vector<std::string> args = {"render",   scene("emissive-glow").string(),
                                           "-o",       pattern,
                                           "--size",   "64x36",
                                           "--frames", "3",
                                           "--fps",    "10",
                                           "-q"};
    const ProcessResult r = runPpfx(args);
    ASSERT_EQ(r.exitCode, 0) << describe(args, r);
    EXPECT_EQ(listDir(dir), (std::vector<std::string>{"frame-00.png", "frame-01.png", "frame-02.png"}));
}

// The pattern is parsed by ppfx, not printf: %% is a percent sign, the width pads with blanks or zeros, and
// anything else after a % is PPR008 (the corpus, render-output-pattern-*).
TEST(RenderCliTest, TheOutputPatternTakesPercentSignsAndAWidth) {
    const fs::path dir = scratchDir("render-pattern");
    const std::string pattern = (dir / "100%%-%3d.png").string();
    const std::vector<std::string> args = {
        "render", scene("emissive-glow").string(), "-o", pattern, "--size", "32x18", "--frames", "2", "-q"};
    const ProcessResult r = runPpfx(args);
    ASSERT_EQ(r.exitCode, 0) << describe(args, r);
    EXPECT_EQ(listDir(dir), (std::vector<std::string>{"100%-  0.png", "100%-  1.png"}));
}

// SIGTERM while a frame sequence is written: render stops between frames with exit 128 + 15; every file
// written is complete and no temporary is left (cli/StopSignals.h).
TEST(RenderCliTest, SigtermStopsAFrameSequenceBetweenFrames) {
    const fs::path dir = scratchDir("render-stop");
    const std::vector<std::string> args = {"render",   scene("emissive-glow").string(),
                                           "-o",       (dir / "f-%03d.png").string(),
                                           "--size",   "640x360",
                                           "--frames", "100"};
    ChildProcess child(ppfxBinary().string(), args, ProcessOptions{});
    ASSERT_GT(child.pid(), 0);
    bool sent = false;
    const auto giveUpAt = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!sent && std::chrono::steady_clock::now() < giveUpAt && procStatusKiB(child.pid(), "VmRSS")) {
        if (listDir(dir).size() >= 3) {
            ::kill(child.pid(),
                   SIGTERM); // ppfx alone: ChildProcess::kill would send a second one to its group
            sent = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const ProcessResult r = child.wait();
    const std::string what = describe(args, r);
    ASSERT_TRUE(sent) << "the render ended before it could be stopped\n" << what;
    EXPECT_EQ(r.signal, 0) << what;
    EXPECT_EQ(r.exitCode, 128 + SIGTERM) << what;
    const std::vector<std::string> files = listDir(dir);
    ASSERT_GE(files.size(), 3u) << what;
    EXPECT_LT(files.size(), 100u) << what;
    EXPECT_NE(r.err.find("stopped by SIGTERM after " + std::to_string(files.size()) + " file(s) written"),
              std::string::npos)
        << what;
    for (std::size_t i = 0; i < files.size(); ++i) {
        char name[16];
        std::snprintf(name, sizeof name, "f-%03zu.png", i);
        ASSERT_EQ(files[i], name) << "frames are written in order, without gaps or temporaries";
        Diagnostics diags;
        const std::optional<image::Image> img = image::readImage((dir / name).string(), diags);
        ASSERT_TRUE(img.has_value()) << name << ": " << formatDiagnostics(diags);
        EXPECT_EQ(img->width, 640) << name;
    }
}

TEST(RenderCliTest, AChainRunsAfterTheDeferredPasses) {
    const fs::path dir = scratchDir("render-chain");
    const fs::path plain = dir / "plain.png";
    const fs::path inverted = dir / "inverted.png";
    const std::string s = scene("emissive-glow").string();
    ASSERT_EQ(runPpfx({"render", s, "-o", plain.string(), "--size", "48x27", "-q"}).exitCode, 0);
    const std::vector<std::string> args = {
        "render", s, "--pp", effect("Inverse.pp").string(), "-o", inverted.string(), "--size", "48x27", "-q"};
    const ProcessResult r = runPpfx(args);
    ASSERT_EQ(r.exitCode, 0) << describe(args, r);
    const auto a = readTestImage(plain);
    const auto b = readTestImage(inverted);
    ASSERT_TRUE(a && b);
    for (int y = 0; y < a->height; ++y) {
        for (int x = 0; x < a->width; ++x) {
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(a->sample(x, y, c) + b->sample(x, y, c), 1.0, 1.5 / 255.0) << x << "," << y;
            }
        }
    }
}

TEST(RenderCliTest, BadInputIsRejectedWithOneDiagnosticAndNoOutput) {
    const fs::path dir = scratchDir("render-bad");
    const fs::path out = dir / "out.png";
    const fs::path s = scene("no-lights");
    expectRejected({"render", s.string(), "-o", out.string(), "--camera", "7"}, "PPD030", {"camera 7"}, out,
                   s);
    expectRejected({"render", s.string(), "-o", out.string(), "--aov", "Colour=x.png"}, "PPD031", {"Albedo"},
                   out, s);
    expectRejected({"render", s.string(), "-o", out.string(), "--size", "0x10"}, "PPR008", {"--size"}, out,
                   s);
    expectRejected({"render", s.string(), "-o", out.string(), "--size", "100000x10"}, "PPR006", {"maximum"},
                   out, s);
    expectRejected({"render", s.string(), "-o", s.string()}, "PPR003", {"overwrite"}, dir / "never.png", s);
    expectRejected({"render", s.string(), "-o", (dir / "out.bmp").string()}, "PPI005", {}, dir / "out.bmp",
                   s);
    expectRejected({"render", (dir / "missing.gltf").string(), "-o", out.string()}, "PPD001", {}, out, s);
    const fs::path badSr =
        writeFile(dir / "bad.sr", "<SceneRenderer Version=\"1\">\n  <Pass Type=\"Lightning\"/>\n"
                                  "</SceneRenderer>\n");
    expectRejected({"render", s.string(), "-o", out.string(), "--sr", badSr.string()}, "PPD021",
                   {badSr.string() + ":2:"}, out, s);
}

} // namespace
