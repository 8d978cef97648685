// Golden images of the deferred passes: each case renders one of the project's test scenes (testScenes())
// through a scene-renderer text at 128x72 and compares one output (the final image or a GBuffer view) with
// tests/data/goldens/deferred/<case>.exr, within the case's line of tolerances.csv there. The formula tests
// (DeferredRenderGLTest, DeferredFeaturesGLTest) say whether a pass is right; these say that it did not
// change, for the passes whose output has no closed form (AO, glow, god rays, EdgeAA, DOF, EndHDR, whole
// renderers).
//
// PPFX_UPDATE_GOLDENS=1 writes the goldens instead of comparing them (the render must still be finite).
// Goldens keep every bit of what the GPU produced: half where every value is a half (the FP16 targets every
// case uses; half the file size of float), float otherwise, ZIP-compressed.
#include "DeferredHarness.h"
#include "GlHarness.h"
#include "TestSupport.h"
#include "image/ImageFile.h"
#include "renderer/GBufferLayout.h"
#include "scene/SceneLoader.h"
#include "testscenes/TestScenes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;

// 16:9 like the scenes' cameras, small enough that the 24 cases stay well under 20 s on llvmpipe, large
// enough that every object of room and bench-30 covers pixels.
constexpr int kWidth = 128;
constexpr int kHeight = 72;

constexpr const char* kImage = "Image"; // GoldenCase::output for the final image

struct GoldenCase {
    std::string name;   // the golden's file stem and the tolerances.csv key
    std::string scene;  // a testScenes() name
    std::string text;   // the scene-renderer document
    std::string output; // kImage or a GBuffer view name (GBufferLayout.h)
};

void PrintTo(const GoldenCase& c, std::ostream* os) {
    *os << c.name;
}

std::string pass(const std::string& type, const std::string& body = "", const std::string& attributes = "") {
    return "<Pass Type=\"" + type + "\"" + attributes + ">" + body + "</Pass>";
}

// The default scene-renderer file as shipped: its goldens change whenever its passes or defaults do.
std::string defaultRendererText() {
    std::ifstream in(sourceDir() / "deferred" / "Deferred.sr", std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<GoldenCase> goldenCases() {
    std::vector<GoldenCase> cases;
    const std::string gbuffer = pass("GBuffer");
    // Every GBuffer view of the showcase scene, read from the GBuffer itself (FP16, the default precision).
    const std::pair<const char*, const char*> views[] = {
        {"gbuffer-albedo-room", "Albedo"},
        {"gbuffer-normals-room", "Normals"},
        {"gbuffer-depth-room", "Depth"},
        {"gbuffer-specularcolor-room", "SpecularColor"},
        {"gbuffer-specularexponent-room", "SpecularExponent"},
        {"gbuffer-selfillumination-room", "SelfIllumination"},
        {"gbuffer-glow-room", "Glow"},
        {"gbuffer-ao-room", "AO"},
    };
    for (const auto& [name, view] : views) {
        cases.push_back({name, "room", srText(gbuffer, "FP16"), view});
    }
    // The same view through the GBufferDebug pass, which is how users look at it.
    cases.push_back({"gbufferdebug-normals-room", "room",
                     srText(gbuffer + pass("GBufferDebug", "", " View=\"Normals\""), "FP16"), kImage});

    const std::string white = "<Float3 Name=\"AmbientColor\">1 1 1</Float3>";
    cases.push_back({"ambient-room", "room", srText(gbuffer + pass("Ambient"), "FP16"), kImage});
    // Lighting alone (no ambient underneath): the room's point and spot light, and the plane under its
    // point light (its FP32 values are checked against float64 in DeferredRenderGLTest; an FP32 golden of
    // this smooth gradient takes 110 KB).
    cases.push_back({"lighting-room", "room", srText(gbuffer + pass("Lighting"), "FP16"), kImage});
    cases.push_back({"lighting-plane-point-light", "plane-point-light",
                     srText(gbuffer + pass("Lighting"), "FP16"), kImage});

    // AO as it lands in RT0.a, where Ambient and Lighting read it.
    cases.push_back(
        {"hbao-ao-inner-corner", "ao-inner-corner", srText(gbuffer + pass("HBAO"), "FP16"), "AO"});
    cases.push_back(
        {"hdao-ao-inner-corner", "ao-inner-corner", srText(gbuffer + pass("HDAO"), "FP16"), "AO"});

    // Glow and god rays alone onto the black image: only their own contribution shows.
    // GlowDownscale 2 instead of 8: at 128x72 the default leaves a 16x9 target in which the panel covers
    // about one texel and the glow peaks at 0.05, too faint for a golden to notice much.
    cases.push_back({"glow-emissive-glow", "emissive-glow",
                     srText(gbuffer + pass("Glow", "<Float Name=\"GlowDownscale\">2</Float>"), "FP16"),
                     kImage});
    cases.push_back(
        {"godrays-emissive-glow", "emissive-glow", srText(gbuffer + pass("GodRays"), "FP16"), kImage});

    // Fog blended over a white-ambient image of the four quads at known depths.
    const std::pair<const char*, const char*> fogModes[] = {
        {"Linear", "<Float Name=\"FogStart\">0.05</Float><Float Name=\"FogEnd\">0.6</Float>"},
        {"Exponential", "<Float Name=\"FogDensity\">2.5</Float>"},
        {"Exponential2", "<Float Name=\"FogDensity\">3</Float>"},
    };
    for (const auto& [mode, params] : fogModes) {
        std::string lower = mode;
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return std::tolower(c); });
        cases.push_back(
            {"depthfog-" + lower + "-fog-depths", "fog-depths",
             srText(gbuffer + pass("Ambient", white) +
                        pass("DepthFog",
                             "<Float4 Name=\"FogColor\">0.6 0.7 0.9 1</Float4>" + std::string(params),
                             std::string(" Mode=\"") + mode + "\""),
                    "FP16"),
             kImage});
    }

    // EdgeAA and DOF on the ambient-lit room (hard silhouettes against walls at many depths).
    cases.push_back(
        {"edgeaa-room", "room", srText(gbuffer + pass("Ambient", white) + pass("EdgeAA"), "FP16"), kImage});
    cases.push_back({"dof-room", "room",
                     srText(gbuffer + pass("Ambient", white) +
                                pass("DOF", "<Float Name=\"FocalPlaneDepth\">5</Float>"
                                            "<Float Name=\"NearPlaneDepth\">1</Float>"
                                            "<Float Name=\"FarPlaneDepth\">9</Float>"),
                            "FP16"),
                     kImage});
    // EndHDR after ambient and lighting: one frame, so the adaptation takes the measured average at once.
    cases.push_back({"endhdr-room", "room",
                     srText(gbuffer + pass("Ambient") + pass("Lighting") + pass("EndHDR"), "FP16"), kImage});

    cases.push_back({"default-room", "room", defaultRendererText(), kImage});
    cases.push_back({"default-bench-30", "bench-30", defaultRendererText(), kImage});
    return cases;
}

// ---- tolerances.csv ----

struct Tolerance {
    double maxAbs = 0.0;
    double meanAbs = 0.0;
    std::string why;
};

fs::path goldenDir() {
    return testDataDir() / "goldens" / "deferred";
}

// case,max_abs,mean_abs,why (the reason may contain commas); '#' starts a comment line.
std::map<std::string, Tolerance> loadTolerances() {
    std::map<std::string, Tolerance> out;
    std::ifstream in(goldenDir() / "tolerances.csv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("case,", 0) == 0) {
            continue; // comments and the header "case,max_abs,mean_abs,why"
        }
        std::stringstream ss(line);
        std::string name;
        std::string maxAbs;
        std::string meanAbs;
        Tolerance t;
        if (std::getline(ss, name, ',') && std::getline(ss, maxAbs, ',') && std::getline(ss, meanAbs, ',')) {
            std::getline(ss, t.why);
            t.maxAbs = std::stod(maxAbs);
            t.meanAbs = std::stod(meanAbs);
            out[name] = t;
        }
    }
    return out;
}

const std::map<std::string, Tolerance>& tolerances() {
    static const std::map<std::string, Tolerance> table = loadTolerances();
    return table;
}

// ---- scenes: written once per process by the test-scene library, loaded by the real loader ----

const deferred::Scene* testScene(const std::string& name) {
    static std::map<std::string, std::unique_ptr<deferred::Scene>> cache;
    if (auto it = cache.find(name); it != cache.end()) {
        return it->second.get();
    }
    const std::optional<deferred::testscenes::TestScene> entry = deferred::testscenes::findTestScene(name);
    if (!entry) {
        ADD_FAILURE() << "no test scene named " << name;
        return nullptr;
    }
    const fs::path file = scratchDir("golden-scene-" + name) / (name + ".glb");
    std::string error;
    if (!entry->write(file, error)) {
        ADD_FAILURE() << "cannot write " << name << ": " << error;
        return nullptr;
    }
    Diagnostics diags;
    std::optional<deferred::Scene> scene = deferred::loadScene(file.string(), diags);
    if (!scene) {
        ADD_FAILURE() << formatDiagnostics(diags);
        return nullptr;
    }
    return cache.emplace(name, std::make_unique<deferred::Scene>(std::move(*scene))).first->second.get();
}

// ---- outputs as file images (top-down) ----

image::Image toFileImage(const reference::RefImage& ref, int channels) {
    image::Image img = image::Image::allocate(ref.width, ref.height, channels, image::PixelType::F32,
                                              image::Encoding::Linear);
    for (int y = 0; y < ref.height; ++y) {
        for (int x = 0; x < ref.width; ++x) {
            const reference::Rgba& p = ref.at(x, ref.height - 1 - y);
            for (int c = 0; c < channels; ++c) {
                img.store(x, y, c, static_cast<float>(p[static_cast<std::size_t>(c)]));
            }
        }
    }
    return img;
}

// A GBuffer view: its channels exactly as stored. Normals' two encoded channels go into R and G of an RGB
// image with B = 0 (a two-channel EXR would be luminance and alpha); decoding them on the CPU would turn
// halves into floats that no longer compress (27 KB instead of 7), and gbufferdebug-normals-room covers
// the decoded picture.
image::Image gbufferView(const deferred::SceneRenderer& r, const std::string& viewName) {
    const deferred::GBufferView* v = deferred::findGBufferView(viewName);
    reference::RefImage sel = readGBuffer(r, v->target);
    for (reference::Rgba& p : sel.pixels) {
        reference::Rgba q{0, 0, 0, 1};
        for (int c = 0; c < v->componentCount; ++c) {
            q[static_cast<std::size_t>(c)] = p[static_cast<std::size_t>(v->firstComponent + c)];
        }
        p = q;
    }
    return toFileImage(sel, v->componentCount == 2 ? 3 : v->componentCount);
}

bool finiteImage(const image::Image& img) {
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            for (int c = 0; c < img.channels; ++c) {
                if (!std::isfinite(img.sample(x, y, c))) {
                    return false;
                }
            }
        }
    }
    return true;
}

// Half when that loses nothing (every value of an FP16 target is a half), float otherwise.
image::PixelType losslessType(const image::Image& f32) {
    for (int y = 0; y < f32.height; ++y) {
        for (int x = 0; x < f32.width; ++x) {
            for (int c = 0; c < f32.channels; ++c) {
                const float v = f32.sample(x, y, c);
                const float h = image::halfToFloat(image::floatToHalf(v));
                if (std::memcmp(&v, &h, sizeof v) != 0) {
                    return image::PixelType::F32;
                }
            }
        }
    }
    return image::PixelType::F16;
}

double peak(const image::Image& img) {
    double p = 0.0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            for (int c = 0; c < img.channels; ++c) {
                p = std::max(p, std::abs(static_cast<double>(img.sample(x, y, c))));
            }
        }
    }
    return p;
}

struct Difference {
    double maxAbs = 0.0;
    double meanAbs = 0.0;
    int worstX = 0;
    int worstY = 0; // top-down, as in an image viewer
    int worstChannel = 0;
};

Difference difference(const image::Image& got, const image::Image& want) {
    Difference d;
    double sum = 0.0;
    for (int y = 0; y < got.height; ++y) {
        for (int x = 0; x < got.width; ++x) {
            for (int c = 0; c < got.channels; ++c) {
                const double e = std::abs(static_cast<double>(got.sample(x, y, c)) - want.sample(x, y, c));
                sum += e;
                if (e > d.maxAbs) {
                    d = {e, 0.0, x, y, c};
                }
            }
        }
    }
    d.meanAbs = sum / (static_cast<double>(got.width) * got.height * got.channels);
    return d;
}

bool updating() {
    const char* v = std::getenv("PPFX_UPDATE_GOLDENS");
    return v != nullptr && std::string(v) == "1";
}

class DeferredGoldenCase : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(DeferredGoldenCase, MatchesTheGoldenWithinItsTolerance) {
    const GoldenCase& c = GetParam();
    const deferred::Scene* scene = testScene(c.scene);
    ASSERT_NE(scene, nullptr);
    Diagnostics diags;
    const std::optional<deferred::SceneCamera> camera =
        deferred::chooseCamera(*scene, -1, static_cast<float>(kWidth) / kHeight, diags);
    ASSERT_TRUE(camera) << formatDiagnostics(diags);
    std::vector<std::string> aovs;
    if (c.output != kImage) {
        ASSERT_NE(deferred::findGBufferView(c.output), nullptr) << c.output;
        aovs.push_back(c.output);
    }
    std::optional<DeferredRun> run = renderScene(*scene, c.text, kWidth, kHeight, *camera, 1, 25.0, aovs);
    ASSERT_TRUE(run);
    const image::Image got =
        c.output == kImage ? toFileImage(run->image, 4) : gbufferView(*run->renderer, c.output);
    ASSERT_TRUE(finiteImage(got)) << c.name << ": the render has NaN or Inf values";

    const fs::path file = goldenDir() / (c.name + ".exr");
    std::optional<image::Image> golden;
    if (fs::exists(file)) {
        Diagnostics readDiags;
        golden = image::readImage(file.string(), readDiags);
        if (!golden && !updating()) {
            FAIL() << formatDiagnostics(readDiags);
        }
    }
    const bool comparable = golden && golden->width == got.width && golden->height == got.height &&
                            golden->channels == got.channels;
    Difference d;
    if (comparable) {
        d = difference(got, *golden);
        std::printf("[  error   ] golden %s: max abs %.3g, mean abs %.3g (worst at x %d, y %d, channel %d)\n",
                    c.name.c_str(), d.maxAbs, d.meanAbs, d.worstX, d.worstY, d.worstChannel);
    }

    if (updating()) {
        fs::create_directories(goldenDir());
        image::WriteOptions options;
        options.type = losslessType(got);
        options.exrCompression = "zip";
        Diagnostics writeDiags;
        ASSERT_TRUE(image::writeImageAtomic(got, file.string(), writeDiags, options))
            << formatDiagnostics(writeDiags);
        std::printf("[  golden  ] PPFX_UPDATE_GOLDENS=1: wrote %s (%s, %ju bytes, peak |value| %.4g)\n",
                    file.string().c_str(), image::pixelTypeName(*options.type),
                    static_cast<std::uintmax_t>(fs::file_size(file)), peak(got));
        return;
    }

    ASSERT_TRUE(golden) << "no golden " << file << "; render it with PPFX_UPDATE_GOLDENS=1";
    ASSERT_TRUE(comparable) << file << " is " << golden->width << "x" << golden->height << "x"
                            << golden->channels << ", the render " << got.width << "x" << got.height << "x"
                            << got.channels << "; regenerate it with PPFX_UPDATE_GOLDENS=1";
    const auto t = tolerances().find(c.name);
    if (t == tolerances().end()) {
        FAIL() << "no line for case " << c.name << " in " << (goldenDir() / "tolerances.csv").string()
               << " (columns: case,max_abs,mean_abs,why)";
    }
    EXPECT_LE(d.maxAbs, t->second.maxAbs)
        << c.name << ": worst at x " << d.worstX << ", y " << d.worstY << " (top-down), channel "
        << d.worstChannel << "; tolerance: " << t->second.why;
    EXPECT_LE(d.meanAbs, t->second.meanAbs) << c.name << "; tolerance: " << t->second.why;
}

std::string testName(const ::testing::TestParamInfo<GoldenCase>& info) {
    std::string s = info.param.name;
    for (char& ch : s) {
        if (std::isalnum(static_cast<unsigned char>(ch)) == 0) {
            ch = '_';
        }
    }
    return s;
}

INSTANTIATE_TEST_SUITE_P(DeferredGoldens, DeferredGoldenCase, ::testing::ValuesIn(goldenCases()), testName);

// Every line of tolerances.csv belongs to a case: a renamed case must not leave its old line behind.
TEST(DeferredGoldensTable, EveryToleranceLineNamesACaseAndSaysWhy) {
    std::set<std::string> names;
    for (const GoldenCase& c : goldenCases()) {
        EXPECT_TRUE(names.insert(c.name).second) << "two cases named " << c.name;
    }
    for (const auto& [name, t] : tolerances()) {
        EXPECT_EQ(names.count(name), 1u) << "tolerances.csv has a line for unknown case " << name;
        EXPECT_FALSE(t.why.empty()) << name << " has no reason";
        EXPECT_GE(t.maxAbs, t.meanAbs) << name;
    }
}

} // namespace
} // namespace ppfx::test
