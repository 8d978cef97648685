// ppfx-view under xvfb-run, driven by its scripted mode: the screenshot equals `ppfx apply`'s output, a
// material edited on disk shows in the next frames, a broken one keeps the last good image and shows its
// diagnostic in the overlay, and the pixel probe reports the known values of known pixels (NaN flagged);
// tuned values are saved where they come from (a class's pushes into its <Controller>) or the overlay says
// why not, screenshots show what `set` and `edit` tuned, and the panels are laid out without overlap at any
// size.
#include "CliSupport.h"
#include "image/Colour.h"
#include "image/ImageFile.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::test;

const char* kXvfbRun = "/usr/bin/xvfb-run";

ProcessResult runViewer(const std::vector<std::string>& args, const fs::path& cwd = {}) {
    std::vector<std::string> all = {"-a", PPFX_VIEWER};
    all.insert(all.end(), args.begin(), args.end());
    ProcessOptions po;
    po.workingDirectory = cwd.string();
    po.timeoutSeconds = 60.0;
    return runProcess(kXvfbRun, all, po);
}

#define REQUIRE_XVFB()                                                                                       \
    if (!fs::exists(kXvfbRun)) {                                                                             \
        GTEST_SKIP() << kXvfbRun << " is absent (Debian package xvfb; cmake/setup-deps.sh installs it)";     \
    }

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in, nullptr, false);
}

::testing::AssertionResult samePixels(const fs::path& a, const fs::path& b) {
    const auto x = readTestImage(a);
    const auto y = readTestImage(b);
    if (!x || !y) {
        return ::testing::AssertionFailure() << "unreadable";
    }
    if (x->width != y->width || x->height != y->height || x->channels != y->channels ||
        x->pixels != y->pixels) {
        return ::testing::AssertionFailure() << a << " and " << b << " differ";
    }
    return ::testing::AssertionSuccess();
}

TEST(ViewerTest, TheScreenshotEqualsTheCommandLinesOutput) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-shot");
    const std::string input = (testDataDir() / "sample.png").string();
    struct Case {
        std::string effect;
        int frames;
        std::string ext;
        std::string input;
    };
    // An animated effect at frame 4 (so the clocks must agree), a float chain to EXR from the HDR sample.
    for (const Case& c : {Case{"OldFilm.pp", 5, ".png", input},
                          Case{"EndHDR.pp", 1, ".exr", (testDataDir() / "sample-hdr.exr").string()}}) {
        const fs::path shot = dir / ("view-" + c.effect + c.ext);
        const fs::path apply = dir / ("apply-" + c.effect + c.ext);
        const std::vector<std::string> va = {c.input,        effect(c.effect).string(),
                                             "--frames",     std::to_string(c.frames),
                                             "--screenshot", shot.string()};
        const ProcessResult v = runViewer(va);
        ASSERT_EQ(v.exitCode, 0) << v.err;
        const ProcessResult a = runPpfx({"apply", effect(c.effect).string(), "-i", c.input, "-o",
                                         apply.string(), "--frame", std::to_string(c.frames - 1), "-q"});
        ASSERT_EQ(a.exitCode, 0) << a.err;
        EXPECT_TRUE(samePixels(shot, apply)) << c.effect;
    }
}

TEST(ViewerTest, EveryEffectOfTheLibraryShowsWhatPpfxApplyWrites) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-effects");
    const std::string photo = (testDataDir() / "sample.png").string();
    int compared = 0;
    for (const auto& e : fs::directory_iterator(sourceDir() / "effects")) {
        if (e.path().extension() != ".pp") {
            continue;
        }
        const std::string name = e.path().stem().string();
        const fs::path shot = dir / (name + "-view.png");
        const fs::path ref = dir / (name + "-apply.png");
        const ProcessResult v =
            runViewer({photo, e.path().string(), "--frames", "3", "--screenshot", shot.string()});
        ASSERT_EQ(v.exitCode, 0) << name << ": " << v.err;
        const ProcessResult a =
            runPpfx({"apply", e.path().string(), "-i", photo, "-o", ref.string(), "--frame", "2", "-q"});
        ASSERT_EQ(a.exitCode, 0) << name << ": " << a.err;
        EXPECT_TRUE(samePixels(shot, ref)) << name;
        ++compared;
    }
    EXPECT_EQ(compared, 41);
}

TEST(ViewerTest, AnEditedMaterialShowsAndABrokenOneKeepsTheLastGoodImage) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-reload");
    writeFile(dir / "sh/tint.frag",
              "#include \"common/postprocess.glsl\"\nuniform sampler2D SourceColor;\n"
              "uniform vec3 Tint;\nvoid main() {\n"
              "    fragColor = vec4(texture(SourceColor, vTexCoord).rgb * Tint, 1.0);\n}\n");
    const std::string mat =
        "<?xml version=\"1.0\"?>\n<Material Version=\"1\">\n  <Shader Fragment=\"sh/tint.frag\" />\n"
        "  <Float3 Name=\"Tint\">TINT</Float3>\n</Material>\n";
    auto material = [&](const std::string& tint) {
        std::string m = mat;
        m.replace(m.find("TINT"), 4, tint);
        return m;
    };
    writeFile(dir / "tint.mat", material("1 0 0"));
    writeFile(dir / "green.mat", material("0 1 0"));
    writeFile(dir / "broken.mat", material("0 1"));
    writeFile(dir / "c.pp",
              "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n"
              "  <General TextureFormat=\"R8G8B8\" />\n  <Pass Material=\"tint.mat\" />\n</PostProcess>\n");
    // The shader broken too, after the material was fixed again: a compile error with its file and line.
    writeFile(dir / "badshader.frag",
              "#include \"common/postprocess.glsl\"\nuniform sampler2D SourceColor;\n"
              "uniform vec3 Tint;\nvoid main() {\n    fragColor = vec4(Tint, 1.0) +;\n}\n");
    writeFile(dir / "s.txt", "frames 2\nprobe 3 2 red.json\ncopy green.mat tint.mat\nwait-reload\n"
                             "probe 3 2 green.json\nstatus good.json\ncopy broken.mat tint.mat\nwait-reload\n"
                             "status broken.json\nprobe 3 2 kept.json\ncopy green.mat tint.mat\nwait-reload\n"
                             "copy badshader.frag sh/tint.frag\nwait-reload\nstatus shader.json\n"
                             "probe 3 2 kept2.json\n");
    const std::string input = (testDataDir() / "sample.png").string();
    const ProcessResult r = runViewer({input, "c.pp", "--script", "s.txt"}, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json red = readJson(dir / "red.json");
    const nlohmann::json green = readJson(dir / "green.json");
    const nlohmann::json kept = readJson(dir / "kept.json");
    const double in0 = red["input"][0].get<double>();
    const double in1 = red["input"][1].get<double>();
    EXPECT_GT(in0, 0.0);
    EXPECT_EQ(red["output"][0].get<double>(), in0);
    EXPECT_EQ(red["output"][1].get<double>(), 0.0);
    EXPECT_EQ(green["output"][0].get<double>(), 0.0);
    EXPECT_EQ(green["output"][1].get<double>(), in1);
    EXPECT_EQ(kept["output"], green["output"]) << "the last good chain stays on screen";
    const nlohmann::json good = readJson(dir / "good.json");
    EXPECT_EQ(good["reloads"], 1);
    // The watcher polls five times a second, so the edit normally shows within a few hundred ms; printed, not
    // asserted (timings never decide a test: a loaded machine or a sanitizer is slower).
    EXPECT_GT(good["lastReloadMs"].get<double>(), 0.0);
    std::printf("[ measured ] hot reload: %.0f ms from the edit to a frame of the reloaded chain\n",
                good["lastReloadMs"].get<double>());
    EXPECT_EQ(good["overlay"], "");
    const nlohmann::json broken = readJson(dir / "broken.json");
    EXPECT_EQ(broken["failedReloads"], 1);
    const std::string overlay = broken["overlay"].get<std::string>();
    EXPECT_NE(overlay.find("tint.mat:4:"), std::string::npos) << overlay;
    EXPECT_NE(overlay.find("error[PPM005]"), std::string::npos) << overlay;
    const nlohmann::json shader = readJson(dir / "shader.json");
    EXPECT_EQ(shader["failedReloads"], 2);
    const std::string shaderOverlay = shader["overlay"].get<std::string>();
    EXPECT_NE(shaderOverlay.find("tint.frag:5"), std::string::npos) << shaderOverlay;
    EXPECT_NE(shaderOverlay.find("error[PPS004]"), std::string::npos) << shaderOverlay;
    EXPECT_EQ(readJson(dir / "kept2.json")["output"], green["output"]);
}

TEST(ViewerTest, TheProbeReportsKnownValuesAndFlagsNaN) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-probe");
    const fs::path img = dir / "in.exr";
    ASSERT_TRUE(
        writeTestImage(img, 4, 3, 4, image::PixelType::F32, image::Encoding::Linear, [](int x, int y, int c) {
            if (x == 2 && y == 1 && c == 1) {
                return std::numeric_limits<float>::quiet_NaN();
            }
            return static_cast<float>(x) * 0.25f + static_cast<float>(y) * 0.125f +
                   static_cast<float>(c) * 0.01f;
        }));
    writeFile(dir / "s.txt", "probe 1 2 a.json\nprobe 2 1 nan.json\nprobe 1 2 inverted.json\nbypass 0 on\n"
                             "probe 1 2 bypassed.json\nbypass 0 off\nprobe 1 2 again.json\n");
    const ProcessResult r =
        runViewer({img.string(), effect("Inverse.pp").string(), "--script", "s.txt"}, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json a = readJson(dir / "a.json");
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(a["input"][c].get<double>(), 1 * 0.25 + 2 * 0.125 + c * 0.01, 1e-7) << c;
    }
    EXPECT_TRUE(a["inputFinite"].get<bool>());
    const nlohmann::json n = readJson(dir / "nan.json");
    EXPECT_FALSE(n["inputFinite"].get<bool>());
    EXPECT_EQ(n["input"][1], "NaN");
    // Inverse's one pass switched off passes its input through (Inverse is an 8-bit sRGB chain: the linear
    // input arrives sRGB-encoded in 8 bits, rounded with the output rule's dither: within 0.5 + 0.48 of a
    // step); on again, it inverts.
    const nlohmann::json inverted = readJson(dir / "inverted.json");
    const nlohmann::json bypassed = readJson(dir / "bypassed.json");
    for (int c = 0; c < 3; ++c) {
        const double encoded = image::linearToSrgb(a["input"][c].get<double>());
        EXPECT_NEAR(bypassed["output"][c].get<double>(), encoded, 0.98 / 255 + 1e-6) << c;
        EXPECT_NEAR(inverted["output"][c].get<double>() + bypassed["output"][c].get<double>(), 1.0, 1e-6)
            << c;
    }
    EXPECT_EQ(readJson(dir / "again.json")["output"], inverted["output"]);
}

fs::path testScene(const std::string& name) {
    static const fs::path dir = scratchDir("viewer-scenes");
    const fs::path p = dir / (name + ".gltf");
    if (!fs::exists(p)) {
        EXPECT_EQ(runProcess(PPFX_MAKE_SCENES, {dir.string(), name}).exitCode, 0);
    }
    return p;
}

TEST(ViewerTest, ASceneScreenshotEqualsPpfxRenderWithChainsAndGBufferViews) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-scene");
    const std::string room = testScene("room").string();
    const std::vector<std::string> size = {"--size", "160x90"};
    // The scene alone and through a chain.
    for (const std::vector<std::string>& chain :
         {std::vector<std::string>{}, std::vector<std::string>{effect("Sepia.pp").string()}}) {
        const fs::path shot = dir / ("view" + std::to_string(chain.size()) + ".png");
        const fs::path ref = dir / ("render" + std::to_string(chain.size()) + ".png");
        std::vector<std::string> va = {room};
        va.insert(va.end(), chain.begin(), chain.end());
        va.insert(va.end(), {"--size", "160x90", "--screenshot", shot.string()});
        const ProcessResult v = runViewer(va);
        ASSERT_EQ(v.exitCode, 0) << v.err;
        std::vector<std::string> ra = {"render", room, "-o", ref.string(), "-q", "--size", "160x90"};
        if (!chain.empty()) {
            ra.insert(ra.end(), {"--pp", chain[0]});
        }
        const ProcessResult r = runPpfx(ra);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(samePixels(shot, ref));
    }
    // The GBuffer depth view and a pass switched off, against a scene-renderer file that says the same.
    writeFile(dir / "s.txt",
              "gbuffer-view Depth\nscreenshot depth.png\ngbuffer-view image\npass Lighting off\n"
              "screenshot unlit.png\n");
    const ProcessResult v = runViewer({room, "--size", "160x90", "--script", "s.txt"}, dir);
    ASSERT_EQ(v.exitCode, 0) << v.err;
    std::string sr = "<SceneRenderer Version=\"1\"><Pass Type=\"GBuffer\"/><Pass Type=\"HBAO\"/>"
                     "<Pass Type=\"HDAO\" Enabled=\"false\"/><Pass Type=\"Ambient\"/><Pass Type=\"Glow\"/>"
                     "<Pass Type=\"Lighting\" Enabled=\"LIT\"/><Pass Type=\"GodRays\"/>"
                     "<Pass Type=\"DepthFog\" Enabled=\"false\"/><Pass Type=\"EdgeAA\"/>"
                     "<Pass Type=\"DOF\" Enabled=\"false\"/><Pass Type=\"EndHDR\"/>"
                     "<Pass Type=\"GBufferDebug\" Enabled=\"DEBUG\" View=\"Depth\"/></SceneRenderer>";
    auto variant = [&](const std::string& lit, const std::string& debug) {
        std::string t = sr;
        t.replace(t.find("LIT"), 3, lit);
        t.replace(t.find("DEBUG"), 5, debug);
        return t;
    };
    writeFile(dir / "depth.sr", variant("true", "true"));
    writeFile(dir / "unlit.sr", variant("false", "false"));
    for (const char* name : {"depth", "unlit"}) {
        const fs::path ref = dir / (std::string(name) + "-render.png");
        const ProcessResult r = runPpfx({"render", room, "--sr", (dir / (std::string(name) + ".sr")).string(),
                                         "-o", ref.string(), "-q", "--size", "160x90"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(samePixels(dir / (std::string(name) + ".png"), ref)) << name;
    }
}

TEST(ViewerTest, TunedValuesAreSavedIntoTheirElementsAndTheRestOfTheFileStays) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-save");
    writeFile(dir / "sh/tint.frag",
              "#include \"common/postprocess.glsl\"\nuniform sampler2D SourceColor;\n"
              "uniform vec3 Tint;\nuniform float Gain;\nvoid main() {\n"
              "    fragColor = vec4(texture(SourceColor, vTexCoord).rgb * Tint * Gain, 1.0);\n}\n");
    const std::string mat = "<?xml version=\"1.0\"?>\n<!-- tuned by hand -->\n<Material Version=\"1\">\n"
                            "  <Shader Fragment=\"sh/tint.frag\" />\n"
                            "  <Float3 Name=\"Tint\" Min=\"0\" Max=\"1\">1 1 1</Float3>  <!-- keep -->\n"
                            "  <Float Name=\"Gain\">1</Float>\n</Material>\n";
    writeFile(dir / "tint.mat", mat);
    // The .pp overrides Gain: its value is saved into the .pp, Tint's into the .mat.
    const std::string pp =
        "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General TextureFormat=\"R8G8B8\" />\n"
        "  <Pass Material=\"tint.mat\">\n    <Float Name=\"Gain\">0.5</Float>\n  </Pass>\n"
        "</PostProcess>\n";
    writeFile(dir / "c.pp", pp);
    writeFile(dir / "s.txt",
              "edit 0.Tint=0.25,0.5,1\nedit 0.Gain=2\nprobe 1 1 edited.json\nsave\nwait-reload\n"
              "status saved.json\nprobe 1 1 reloaded.json\n");
    const ProcessResult r =
        runViewer({(testDataDir() / "sample.png").string(), "c.pp", "--script", "s.txt"}, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::string expectMat = mat;
    expectMat.replace(expectMat.find(">1 1 1<"), 7, ">0.25 0.5 1<");
    EXPECT_EQ(*fileBytes(dir / "tint.mat"), expectMat);
    std::string expectPp = pp;
    expectPp.replace(expectPp.find(">0.5<"), 5, ">2<");
    EXPECT_EQ(*fileBytes(dir / "c.pp"), expectPp);
    const nlohmann::json saved = readJson(dir / "saved.json");
    EXPECT_EQ(saved["failedReloads"], 0);
    EXPECT_GE(saved["reloads"].get<int>(), 1);
    EXPECT_EQ(readJson(dir / "reloaded.json")["output"], readJson(dir / "edited.json")["output"])
        << "the reloaded files hold the tuned values";
}

// `ppfx apply CHAIN -i sample.png -o OUT` with these --set values, for the comparisons below.
fs::path applied(const fs::path& dir, const std::string& name, const fs::path& chain,
                 const std::vector<std::string>& sets) {
    const fs::path out = dir / (name + ".png");
    std::vector<std::string> args = {"apply", chain.string(), "-i", (testDataDir() / "sample.png").string(),
                                     "-o",    out.string(),   "-q"};
    for (const std::string& s : sets) {
        args.insert(args.end(), {"--set", s});
    }
    const ProcessResult a = runPpfx(args);
    EXPECT_EQ(a.exitCode, 0) << a.err;
    return out;
}

TEST(ViewerTest, AValueAClassPushesIsSavedIntoItsControllerElementAndTheReloadUsesIt) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-save-controller");
    // The class pushes Toned, LightColor and (into the chain's last pass) EffectWeight at every load: they
    // are saved into <Controller>, Toned's element changed in place, the other two added after it.
    const std::string pp = "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n"
                           "  <General TextureFormat=\"R8G8B8\" />\n"
                           "  <Controller Class=\"PostProcessSepia\">\n"
                           "    <Float Name=\"Toned\">0.8</Float>\n"
                           "  </Controller>\n"
                           "  <Pass Material=\"PostProcess/ColorSepia.mat\" />\n</PostProcess>\n";
    writeFile(dir / "original.pp", pp);
    writeFile(dir / "c.pp", pp);
    // The shipped form: a self-closing <Controller> gets its first child.
    writeFile(dir / "shipped.pp", *fileBytes(effect("Sepia.pp")));
    writeFile(dir / "s.txt", "edit 0.Toned=0.5\nedit 0.LightColor=1,0.8,0.6\nedit 0.EffectWeight=0.75\n"
                             "screenshot edited.png\nsave\nwait-reload\nstatus saved.json\n"
                             "screenshot reloaded.png\n");
    const ProcessResult r =
        runViewer({(testDataDir() / "sample.png").string(), "c.pp", "--script", "s.txt"}, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::string expect = pp;
    expect.replace(expect.find(">0.8<"), 5, ">0.5<");
    expect.insert(expect.find("  </Controller>"), "    <Float Name=\"EffectWeight\">0.75</Float>\n"
                                                  "    <Float3 Name=\"LightColor\">1 0.8 0.6</Float3>\n");
    EXPECT_EQ(*fileBytes(dir / "c.pp"), expect);
    const nlohmann::json saved = readJson(dir / "saved.json");
    EXPECT_EQ(saved["saveErrors"], "");
    EXPECT_EQ(saved["unsavedEdits"], 0);
    EXPECT_EQ(saved["failedReloads"], 0);
    EXPECT_GE(saved["reloads"].get<int>(), 1);
    const fs::path ref = applied(dir, "apply-set", dir / "original.pp",
                                 {"PostProcessSepia.Toned=0.5", "PostProcessSepia.LightColor=1,0.8,0.6",
                                  "PostProcessSepia.EffectWeight=0.75"});
    EXPECT_TRUE(samePixels(dir / "edited.png", ref));
    EXPECT_TRUE(samePixels(dir / "reloaded.png", ref)) << "the reloaded chain gets the tuned values";
    EXPECT_FALSE(samePixels(ref, applied(dir, "apply-plain", dir / "original.pp", {})));

    writeFile(dir / "s2.txt", "edit 0.Toned=0.25\nsave\nwait-reload\nscreenshot shipped.png\n");
    const ProcessResult r2 =
        runViewer({(testDataDir() / "sample.png").string(), "shipped.pp", "--script", "s2.txt"}, dir);
    ASSERT_EQ(r2.exitCode, 0) << r2.err;
    std::string shipped = *fileBytes(effect("Sepia.pp"));
    const std::string tag = "<Controller Class=\"PostProcessSepia\" />";
    ASSERT_NE(shipped.find(tag), std::string::npos);
    shipped.replace(shipped.find(tag), tag.size(),
                    "<Controller Class=\"PostProcessSepia\">\n    <Float Name=\"Toned\">0.25</Float>\n"
                    "  </Controller>");
    EXPECT_EQ(*fileBytes(dir / "shipped.pp"), shipped);
    EXPECT_TRUE(samePixels(dir / "shipped.png", applied(dir, "apply-shipped", effect("Sepia.pp"),
                                                        {"PostProcessSepia.Toned=0.25"})));
}

TEST(ViewerTest, AValueNoAttributeExpressesIsNotSavedAndTheOverlaySaysWhy) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-save-refused");
    for (const char* e : {"Bloom.pp", "OldFilm.pp", "Sepia.pp"}) {
        writeFile(dir / e, *fileBytes(effect(e)));
    }
    std::vector<std::pair<fs::path, std::string>> materials; // the library's: a wrong save would change them
    for (const char* m :
         {"ColorDownFilter8.mat", "ColorBrightPass.mat", "ColorOldFilm.mat", "ColorSepia.mat"}) {
        const fs::path p = sourceDir() / "materials/PostProcess" / m;
        materials.emplace_back(p, *fileBytes(p));
    }
    // Passes 0-6 are Bloom's, 7 OldFilm's: ScaleX is derived (1/Strength), pass 1's EffectWeight is the
    // EffectWeight rule's fixed 1, and OldFilm is named by Pass Class, which has no element for attributes.
    writeFile(dir / "s.txt", "edit 0.ScaleX=0.25\nedit 1.EffectWeight=0.5\nedit 7.EffectWeight=0.5\nsave\n"
                             "status refused.json\n");
    const ProcessResult r = runViewer(
        {(testDataDir() / "sample.png").string(), "Bloom.pp", "OldFilm.pp", "--script", "s.txt"}, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = readJson(dir / "refused.json");
    const std::string why = j["saveErrors"].get<std::string>();
    EXPECT_NE(why.find("Bloom.pp:4:3: error[PPR012]: cannot save 'ScaleX' of pass 0"), std::string::npos)
        << why;
    EXPECT_NE(why.find("derives it from its attribute(s) Strength"), std::string::npos) << why;
    EXPECT_NE(why.find("'EffectWeight' of pass 1 (ColorBrightPass)"), std::string::npos) << why;
    EXPECT_NE(why.find("the EffectWeight rule"), std::string::npos) << why;
    EXPECT_NE(why.find("OldFilm.pp:4:3: error[PPR012]"), std::string::npos) << why;
    EXPECT_NE(why.find("<Pass Class=\"PostProcessOldFilm\">"), std::string::npos) << why;
    EXPECT_EQ(j["unsavedEdits"], 3) << "what was not saved stays tuned";
    EXPECT_EQ(*fileBytes(dir / "Bloom.pp"), *fileBytes(effect("Bloom.pp")));
    EXPECT_EQ(*fileBytes(dir / "OldFilm.pp"), *fileBytes(effect("OldFilm.pp")));

    // An attribute given by --set wins over the file at every load: saving it there would change nothing.
    writeFile(dir / "s2.txt", "edit 0.Toned=0.5\nsave\nstatus cli.json\n");
    const ProcessResult r2 = runViewer({(testDataDir() / "sample.png").string(), "Sepia.pp", "--set",
                                        "PostProcessSepia.Toned=0.3", "--script", "s2.txt"},
                                       dir);
    ASSERT_EQ(r2.exitCode, 0) << r2.err;
    const std::string cli = readJson(dir / "cli.json")["saveErrors"].get<std::string>();
    EXPECT_NE(cli.find("given by --set PostProcessSepia.Toned"), std::string::npos) << cli;
    EXPECT_EQ(*fileBytes(dir / "Sepia.pp"), *fileBytes(effect("Sepia.pp")));
    for (const auto& [path, bytes] : materials) {
        EXPECT_EQ(*fileBytes(path), bytes) << path;
    }
}

TEST(ViewerTest, AScreenshotShowsWhatSetAndEditTuned) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-shot-tuned");
    // A class attribute by `set` (it reaches the pass through the class's push), then a pass parameter by
    // `edit` (as a widget): each screenshot is `ppfx apply` with the same --set.
    writeFile(dir / "s.txt", "screenshot plain.png\nset PostProcessSepia.Toned=0.5\nscreenshot set.png\n"
                             "edit 0.Toned=0.25\nscreenshot edited.png\n");
    const ProcessResult r = runViewer(
        {(testDataDir() / "sample.png").string(), effect("Sepia.pp").string(), "--script", "s.txt"}, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const fs::path plain = applied(dir, "apply-plain", effect("Sepia.pp"), {});
    EXPECT_TRUE(samePixels(dir / "plain.png", plain));
    EXPECT_TRUE(samePixels(dir / "set.png",
                           applied(dir, "apply-set", effect("Sepia.pp"), {"PostProcessSepia.Toned=0.5"})));
    EXPECT_TRUE(
        samePixels(dir / "edited.png", applied(dir, "apply-edit", effect("Sepia.pp"),
                                               {"PostProcessSepia.Toned=0.5", "ColorSepia.Toned=0.25"})));
    EXPECT_FALSE(samePixels(dir / "set.png", plain));
    EXPECT_FALSE(samePixels(dir / "edited.png", plain));
    EXPECT_FALSE(samePixels(dir / "edited.png", dir / "set.png"));
}

bool overlap(const nlohmann::json& a, const nlohmann::json& b) {
    auto v = [](const nlohmann::json& p, const char* k) { return p[k].get<double>(); };
    return v(a, "x") < v(b, "x") + v(b, "width") && v(b, "x") < v(a, "x") + v(a, "width") &&
           v(a, "y") < v(b, "y") + v(b, "height") && v(b, "y") < v(a, "y") + v(a, "height");
}

void expectTidy(const nlohmann::json& layout, int width, int height, const std::string& what) {
    EXPECT_EQ(layout["window"], nlohmann::json::array({width, height})) << what;
    const nlohmann::json& panels = layout["panels"];
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const nlohmann::json& p = panels[i];
        const std::string name = what + " " + p["name"].get<std::string>();
        EXPECT_GT(p["width"].get<double>(), 0.0) << name;
        EXPECT_GT(p["height"].get<double>(), 0.0) << name;
        EXPECT_GE(p["x"].get<double>(), 0.0) << name;
        EXPECT_GE(p["y"].get<double>(), 0.0) << name;
        EXPECT_LE(p["x"].get<double>() + p["width"].get<double>(), width) << name;
        EXPECT_LE(p["y"].get<double>() + p["height"].get<double>(), height) << name;
        EXPECT_EQ(p["clippedLabels"], nlohmann::json::array()) << name;
        for (std::size_t k = i + 1; k < panels.size(); ++k) {
            EXPECT_FALSE(overlap(p, panels[k])) << name << " overlaps " << panels[k]["name"];
        }
    }
    EXPECT_FALSE(layout["anyLabelClipped"].get<bool>()) << what;
}

TEST(ViewerTest, PanelsDoNotOverlapStayInTheWindowAndTheirLabelsFitAtAnySize) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-layout");
    // A scene (the Scene panel, with its "GBuffer view" combo), a chain, and a value that cannot be saved
    // (the messages panel): every panel there is, at the default size and after two resizes.
    writeFile(dir / "s.txt", "set ColorSepia.Toned=0.5\nedit 0.Toned=0.4\nsave\nlayout default.json\n"
                             "resize 1000 640\nlayout smaller.json\nresize 1400 900\nlayout larger.json\n");
    const ProcessResult r = runViewer(
        {testScene("room").string(), effect("Sepia.pp").string(), "--size", "160x90", "--script", "s.txt"},
        dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json first = readJson(dir / "default.json");
    std::set<std::string> names;
    for (const nlohmann::json& p : first["panels"]) {
        names.insert(p["name"].get<std::string>());
    }
    EXPECT_EQ(names, (std::set<std::string>{"Chain", "Probe", "Scene", "Messages"}));
    expectTidy(first, 1280, 800, "default");
    expectTidy(readJson(dir / "smaller.json"), 1000, 640, "1000x640");
    expectTidy(readJson(dir / "larger.json"), 1400, 900, "1400x900");
}

TEST(ViewerTest, DroppedFilesAddChainsAndReplaceTheInput) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-drop");
    writeFile(dir / "notes.txt", "not an image\n");
    const std::string photo = (testDataDir() / "sample.png").string();
    const std::string hdr = (testDataDir() / "sample-hdr.exr").string();
    writeFile(dir / "s.txt", "probe 5 5 plain.json\ndrop " + effect("Inverse.pp").string() +
                                 "\nprobe 5 5 inverted.json\ndrop notes.txt\nstatus bad.json\ndrop " + hdr +
                                 "\nstatus hdr.json\ndrop " + testScene("no-lights").string() +
                                 "\nstatus scene.json\n");
    const ProcessResult r = runViewer({photo, "--size", "64x36", "--script", "s.txt"}, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json plain = readJson(dir / "plain.json");
    const nlohmann::json inverted = readJson(dir / "inverted.json");
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(plain["output"][c], plain["input"][c]) << "no chain: the input as it is";
        EXPECT_NEAR(inverted["output"][c].get<double>(), 1.0 - plain["input"][c].get<double>(), 1e-6);
    }
    const nlohmann::json bad = readJson(dir / "bad.json");
    EXPECT_NE(bad["dropErrors"].get<std::string>().find("error["), std::string::npos) << bad.dump();
    EXPECT_EQ(bad["input"], photo) << "a file that cannot be opened changes nothing";
    const nlohmann::json h = readJson(dir / "hdr.json");
    EXPECT_EQ(h["input"], hdr);
    EXPECT_EQ(h["chains"].size(), 1u);
    EXPECT_EQ(h["overlay"], "");
    const nlohmann::json sc = readJson(dir / "scene.json");
    EXPECT_EQ(sc["size"], nlohmann::json::array({64, 36}));
    EXPECT_EQ(sc["overlay"], "");
}

TEST(ViewerTest, ABadScriptIsRefusedWithItsLine) {
    REQUIRE_XVFB();
    const fs::path dir = scratchDir("viewer-badscript");
    writeFile(dir / "s.txt", "frames 1\nzoom 4\n");
    const ProcessResult r = runViewer(
        {(testDataDir() / "sample.png").string(), effect("Inverse.pp").string(), "--script", "s.txt"}, dir);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("s.txt:2:1: error[PPR011]"), std::string::npos) << r.err;
}

} // namespace
