// The seed's example chain (EdgeDetect, Inverse, OldFilm in R8G8B8) on photos: each pass gives what its
// formula gives, within 1 LSB, when fed the GPU's own output of the previous pass.
#include "GlHarness.h"
#include "TestSupport.h"
#include "image/ImageFile.h"
#include "reference/Reference.h"

#include <cmath>

namespace ppfx::test {
namespace {

void checkSeedChain(const image::Image& photo, const std::string& label) {
    const std::vector<std::string> materials = {
        "PostProcess/ColorEdgeDetect.mat", "PostProcess/ColorInverse.mat", "PostProcess/ColorOldFilm.mat"};
    const std::vector<std::string> names = {"ColorEdgeDetect", "ColorInverse", "ColorOldFilm"};
    const std::string dir = scratchDir("seed-" + label).string();
    reference::ReferenceRegistry refs;
    reference::registerBuiltinReferences(refs);
    runtime::FrameTime t;
    t.time = 0.9;
    reference::RefImage previous = reference::fromImage(photo);
    for (std::size_t n = 1; n <= materials.size(); ++n) {
        std::string text =
            "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General TextureFormat=\"R8G8B8\" />\n";
        for (std::size_t i = 0; i < n; ++i) {
            text += std::string("  <Pass ") + (i == 2 ? "Class=\"PostProcessOldFilm\" " : "") +
                    "Material=\"" + materials[i] + "\" />\n";
        }
        text += "</PostProcess>\n";
        const std::string chain =
            writeFile(std::filesystem::path(dir) / ("prefix" + std::to_string(n) + ".pp"), text).string();
        auto run = runChain({chain}, photo, t, 3);
        ASSERT_TRUE(run);
        const runtime::LoadedPass& pass = run->instance->chain().passes[n - 1];
        reference::ReferenceInputs in;
        in.source = &previous;
        in.params = &pass.params;
        in.width = photo.width;
        in.height = photo.height;
        for (const auto& [name, value] : pass.params.all()) {
            if (value.type == format::ParamType::Texture && !value.texture.generator.empty()) {
                Diagnostics d;
                in.textures[name] = reference::fromImage(*registries()
                                                              .textures.find(value.texture.generator)
                                                              ->generate(value.texture.args, t.seed, {}, d));
            }
        }
        const reference::RefImage expected = (*refs.find(names[n - 1]))(in);
        double worst = 0;
        for (int y = 0; y < photo.height; ++y) {
            for (int x = 0; x < photo.width; ++x) {
                for (int k = 0; k < 3; ++k) {
                    const double e = std::clamp(expected.at(x, y)[k], 0.0, 1.0);
                    worst = std::max(worst, std::fabs(run->ref.at(x, y)[k] - e));
                }
            }
        }
        EXPECT_LE(worst * 255.0, 1.0 + 1e-4) << label << ": pass " << n << " (" << names[n - 1] << ") is "
                                             << worst * 255.0 << " LSB from its formula";
        std::printf("[  error   ] seed chain on %s, pass %zu %s: %.3f LSB\n", label.c_str(), n,
                    names[n - 1].c_str(), worst * 255.0);
        previous = run->ref; // the next pass is checked on what the GPU really produced
    }
}

TEST(SeedChainGLTest, EachPassMatchesItsFormulaOnTheShippedSample) {
    Diagnostics d;
    auto photo = image::readImage((testDataDir() / "sample.png").string(), d);
    ASSERT_TRUE(photo) << formatDiagnostics(d);
    checkSeedChain(*photo, "sample");
}

TEST(SeedChainGLTest, EachPassMatchesItsFormulaOnARealPhoto) {
    const auto path = sharedDataDir() / "ldr/photos/tahoe-gps.jpg";
    if (!std::filesystem::exists(path)) {
        GTEST_SKIP() << "../shared/data is absent (" << path << "): skipping the real-photo check";
    }
    Diagnostics d;
    auto photo = image::readImage(path.string(), d);
    ASSERT_TRUE(photo) << formatDiagnostics(d);
    checkSeedChain(*photo, "tahoe");
}

} // namespace
} // namespace ppfx::test
