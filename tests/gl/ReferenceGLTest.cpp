// Every shipped material against its float64 CPU reference, in each TextureFormat, with tolerances as data.
#include "GlHarness.h"
#include "TestSupport.h"
#include "reference/Reference.h"

#include <cmath>
#include <cstdio>

namespace ppfx::test {
namespace {

struct Tolerance {
    const char* material;
    const char* format;
    double maxAbs;   // absolute, in the working space
    double relative; // added: relative * max(1, |reference|)
    const char* why;
};

// Measured on llvmpipe (Mesa 22.3, LLVM 15). 8-bit targets: the GPU rounds to nearest, so at most 1 LSB from
// the exact value (worst seen: 0.88 LSB, OldFilm). Half targets: the target's own rounding (relative 2^-10).
// Float targets: float32 arithmetic (worst seen 4.5e-6).
constexpr Tolerance kTolerances[] = {
    {"*", "R8G8B8", 1.0 / 255 + 1e-6, 0.0, "8-bit rounding"},
    {"*", "R8G8B8A8", 1.0 / 255 + 1e-6, 0.0, "8-bit rounding"},
    {"*", "R16G16B16A16F", 0.0, 1.0 / 1024, "half precision of the target"},
    {"*", "R32G32B32A32F", 1e-5, 1e-6, "float32 arithmetic"},
    // The formula multiplies tap differences by 6 (5 * 1.2): the float32 texture-coordinate rounding of the
    // taps (about 3e-6 of a texel here) shows up as 5e-5.
    {"ColorEdgeDetect", "R32G32B32A32F", 2e-4, 1e-6, "kernel taps amplify coordinate rounding by 6"},
};

Tolerance toleranceFor(const std::string& material, const std::string& format) {
    const Tolerance* best = nullptr;
    for (const Tolerance& t : kTolerances) {
        if (t.format == format &&
            (t.material == material || (std::string(t.material) == "*" && best == nullptr))) {
            best = &t;
        }
    }
    return *best;
}

struct Case {
    std::string material;
    std::string format;
    std::string chainClass; // Pass/@Class
};

class ReferenceGLTest : public ::testing::TestWithParam<Case> {};

TEST_P(ReferenceGLTest, MatchesFloat64Reference) {
    const Case& c = GetParam();
    const bool floatFormat = c.format.find('F') != std::string::npos;
    const bool alpha = c.format != "R8G8B8";
    const std::string dir = scratchDir("ref-" + c.material + "-" + c.format).string();
    std::string chainText =
        "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General TextureFormat=\"" + c.format +
        "\"/>\n  <Pass " + (c.chainClass.empty() ? std::string() : "Class=\"" + c.chainClass + "\" ") +
        "Material=\"PostProcess/" + c.material + ".mat\"/>\n</PostProcess>\n";
    const std::string chain = writeFile(std::filesystem::path(dir) / "c.pp", chainText).string();
    // Float chains get linear float input with values outside [0,1]; 8-bit chains 8-bit input.
    image::Image input = floatFormat ? makePattern(37, 23, 4, image::PixelType::F32, -0.5, 2.5)
                                     : makePattern(37, 23, alpha ? 4 : 3, image::PixelType::U8);
    runtime::FrameTime time;
    time.time = 0.73;
    time.seed = 5;
    std::optional<ChainRun> run = runChain({chain}, input, time, alpha ? 4 : 3);
    ASSERT_TRUE(run);

    reference::ReferenceRegistry refs;
    reference::registerBuiltinReferences(refs);
    const reference::ReferenceFunction* fn = refs.find(c.material);
    ASSERT_NE(fn, nullptr) << "no reference for " << c.material;
    const runtime::LoadedPass& pass = run->instance->chain().passes[0];
    reference::RefImage source = reference::fromImage(input);
    reference::ReferenceInputs in;
    in.source = &source;
    in.scene = &source;
    in.params = &pass.params;
    in.width = input.width;
    in.height = input.height;
    for (const auto& [name, value] : pass.params.all()) {
        if (value.type == format::ParamType::Texture && !value.texture.generator.empty()) {
            Diagnostics d;
            auto img = registries()
                           .textures.find(value.texture.generator)
                           ->generate(value.texture.args, time.seed, {}, d);
            ASSERT_TRUE(img) << formatDiagnostics(d);
            in.textures[name] = reference::fromImage(*img);
        }
    }
    reference::RefImage expected = (*fn)(in);
    const Tolerance tol = toleranceFor(c.material, c.format);
    double worst = 0;
    int bad = 0;
    for (int y = 0; y < input.height; ++y) {
        for (int x = 0; x < input.width; ++x) {
            for (int k = 0; k < (alpha ? 4 : 3); ++k) {
                double e = expected.at(x, y)[k];
                if (!floatFormat) {
                    e = std::clamp(e, 0.0, 1.0); // 8-bit targets store [0,1]
                }
                if (c.format == "R16G16B16A16F") {
                    e = reference::quantizeHalf(e);
                }
                const double got = run->ref.at(x, y)[k];
                const double err = std::fabs(got - e);
                const double limit = tol.maxAbs + tol.relative * std::max(1.0, std::fabs(e));
                worst = std::max(worst, err);
                if (!(err <= limit) && ++bad <= 5) {
                    ADD_FAILURE() << c.material << " " << c.format << " pixel (" << x << "," << y
                                  << ") channel " << k << ": gpu " << got << ", reference " << e << ", error "
                                  << err << " > " << limit << " (" << tol.why << ")";
                }
            }
        }
    }
    RecordProperty("max_abs_error", std::to_string(worst));
    std::printf("[  error   ] %s %s max abs %.3g (limit %.3g)\n", c.material.c_str(), c.format.c_str(), worst,
                tol.maxAbs + tol.relative);
    EXPECT_EQ(bad, 0) << "worst error " << worst;
    if (!floatFormat || c.material == "ColorOldFilm") {
        return;
    }
    // Float chains must keep values beyond [0,1] that the formula produces: the test input has them, so the
    // reference has them, and the comparison above has checked them.
}

std::vector<Case> allCases() {
    std::vector<Case> out;
    for (const char* f : {"R8G8B8", "R8G8B8A8", "R16G16B16A16F", "R32G32B32A32F"}) {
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

} // namespace
} // namespace ppfx::test
