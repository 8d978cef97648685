// The float64 chain reference of the accuracy report, without a GPU: a two-pass chain equals its two
// materials' references composed by hand (each reading the previous reference's result, never the GPU's),
// with ingest and egress by the sRGB curves and each target's range; a pass without a reference is reported.
#include "DiagnosticMatchers.h"
#include "TestSupport.h"
#include "accuracy/ChainReference.h"
#include "classes/Builtins.h"
#include "effects/DeferredClasses.h"
#include "image/Colour.h"
#include "plan/ChainPlan.h"
#include "runtime/ChainLoader.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace {

using namespace ppfx;
using reference::RefImage;

class AccuracyChainReferenceTest : public ::testing::Test {
protected:
    void SetUp() override {
        effects::registerBuiltins(registries);
        deferred::registerDeferredClasses(registries);
        reference::registerBuiltinReferences(references);
        deferred::registerDeferredReferences(references);
        dir = test::scratchDir(std::string("chainref-") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        // A picture with values across [0, 1], alpha varying too.
        input = RefImage::make(9, 7);
        for (int y = 0; y < input.height; ++y) {
            for (int x = 0; x < input.width; ++x) {
                input.at(x, y) = {x / 8.0, y / 6.0, ((x * 5 + y * 3) % 11) / 10.0, 0.25 + 0.75 * (x % 2)};
            }
        }
    }

    runtime::LoadedChain load(const std::string& format, const std::vector<std::string>& materials) {
        std::string text =
            "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General TextureFormat=\"" + format +
            "\"/>\n";
        for (const std::string& m : materials) {
            text += "  <Pass Material=\"" + m + "\"/>\n";
        }
        text += "</PostProcess>\n";
        const std::string file = test::writeFile(dir / "chain.pp", text).string();
        Diagnostics d;
        std::optional<runtime::LoadedChain> c =
            runtime::loadChains({file}, format::SearchPaths::defaults(), registries, {}, d);
        EXPECT_TRUE(c) << formatDiagnostics(d);
        return c ? std::move(*c) : runtime::LoadedChain{};
    }

    RefImage apply(const runtime::LoadedPass& pass, const RefImage& source, const RefImage& scene) {
        const reference::ReferenceFunction* fn = references.find(pass.name());
        EXPECT_NE(fn, nullptr) << pass.name();
        reference::ReferenceInputs in;
        in.source = &source;
        in.scene = &scene;
        in.params = &pass.params;
        in.width = source.width;
        in.height = source.height;
        return (*fn)(in);
    }

    static void expectEqual(const RefImage& a, const RefImage& b) {
        ASSERT_EQ(a.width, b.width);
        ASSERT_EQ(a.height, b.height);
        for (std::size_t i = 0; i < a.pixels.size(); ++i) {
            for (int k = 0; k < 4; ++k) {
                ASSERT_DOUBLE_EQ(a.pixels[i][k], b.pixels[i][k]) << "pixel " << i << " channel " << k;
            }
        }
    }

    runtime::Registries registries;
    reference::ReferenceRegistry references;
    std::filesystem::path dir;
    RefImage input;
};

TEST_F(AccuracyChainReferenceTest, EightBitChainIsTheTwoReferencesComposed) {
    runtime::LoadedChain chain =
        load("R8G8B8A8", {"PostProcess/ColorSepia.mat", "PostProcess/ColorEdgeDetect.mat"});
    ASSERT_EQ(chain.passes.size(), 2u);
    Diagnostics d;
    plan::PlanOptions po; // 8-bit sRGB output: no ingest, no egress
    const std::optional<plan::ChainPlan> plan =
        plan::planChain(chain, input.width, input.height, image::Encoding::Srgb, po, d);
    ASSERT_TRUE(plan) << formatDiagnostics(d);
    ASSERT_EQ(plan->steps.size(), 2u);

    accuracy::ChainReference ref(references, registries, 0);
    EXPECT_TRUE(ref.missingReferences(chain).empty());
    const std::optional<accuracy::ChainReferenceResult> r = ref.run(chain, *plan, input, d);
    ASSERT_TRUE(r) << formatDiagnostics(d);

    auto clamp01 = [](RefImage img) {
        for (auto& p : img.pixels) {
            for (double& v : p) {
                v = std::clamp(v, 0.0, 1.0);
            }
        }
        return img;
    };
    const RefImage first = clamp01(apply(chain.passes[0], input, input));
    const RefImage second = clamp01(apply(chain.passes[1], first, input));
    expectEqual(r->working, second);
    expectEqual(r->output, second);
    EXPECT_EQ(r->workingStep, 1);
    // The composition is not the second pass alone: the test could tell a chain that skipped a pass.
    const RefImage alone = clamp01(apply(chain.passes[1], input, input));
    EXPECT_NE(alone.pixels, second.pixels);
}

TEST_F(AccuracyChainReferenceTest, FloatChainIngestsAndEgressesByTheSrgbCurves) {
    runtime::LoadedChain chain =
        load("R32G32B32A32F", {"PostProcess/ColorInverse.mat", "PostProcess/ColorSepia.mat"});
    ASSERT_EQ(chain.passes.size(), 2u);
    Diagnostics d;
    plan::PlanOptions po;
    po.outputType = image::PixelType::U8;
    po.outputSpace = plan::Space::Srgb;
    const std::optional<plan::ChainPlan> plan =
        plan::planChain(chain, input.width, input.height, image::Encoding::Srgb, po, d);
    ASSERT_TRUE(plan) << formatDiagnostics(d);
    ASSERT_EQ(plan->steps.size(), 4u); // ingest, two passes, egress

    accuracy::ChainReference ref(references, registries, 0);
    const std::optional<accuracy::ChainReferenceResult> r = ref.run(chain, *plan, input, d);
    ASSERT_TRUE(r) << formatDiagnostics(d);

    RefImage linear = input;
    for (auto& p : linear.pixels) {
        for (int k = 0; k < 3; ++k) {
            p[k] = image::srgbToLinear(p[k]);
        }
    }
    const RefImage first = apply(chain.passes[0], linear, linear); // float targets: no clamp
    const RefImage second = apply(chain.passes[1], first, linear);
    expectEqual(r->working, second);
    RefImage out = second;
    for (auto& p : out.pixels) {
        for (int k = 0; k < 4; ++k) {
            p[k] = std::clamp(k < 3 ? image::linearToSrgb(p[k]) : p[k], 0.0, 1.0);
        }
    }
    expectEqual(r->output, out);
    EXPECT_EQ(r->workingStep, 2);
}

TEST_F(AccuracyChainReferenceTest, TargetRangesAreKeptPrecisionIsNot) {
    RefImage img = RefImage::make(1, 1, {-0.5, 0.3001, 70000.0, 0.2});
    plan::Step st;
    st.format = format::TextureFormat::R8G8B8;
    RefImage a = img;
    accuracy::ChainReference::applyTargetRange(a, st);
    EXPECT_EQ(a.at(0, 0)[0], 0.0);
    EXPECT_EQ(a.at(0, 0)[1], 0.3001); // not rounded to 8 bits
    EXPECT_EQ(a.at(0, 0)[2], 1.0);
    EXPECT_EQ(a.at(0, 0)[3], 1.0); // R8G8B8 keeps alpha 1
    st.format = format::TextureFormat::R16G16B16A16F;
    RefImage h = img;
    accuracy::ChainReference::applyTargetRange(h, st);
    EXPECT_EQ(h.at(0, 0)[0], -0.5);
    EXPECT_EQ(h.at(0, 0)[1], 0.3001); // not rounded to half
    EXPECT_EQ(h.at(0, 0)[2], 65504.0);
    EXPECT_EQ(h.at(0, 0)[3], 0.2);
    st.format = format::TextureFormat::R32G32B32A32F;
    RefImage f = img;
    accuracy::ChainReference::applyTargetRange(f, st);
    EXPECT_EQ(f.at(0, 0)[2], 70000.0);
}

TEST_F(AccuracyChainReferenceTest, APassWithoutReferenceIsReported) {
    test::writeFile(dir / "s.frag", "void main() {}\n");
    test::writeFile(dir / "Tint.mat",
                    "<Material Version=\"1\">\n  <Shader Fragment=\"s.frag\"/>\n</Material>\n");
    runtime::LoadedChain chain = load("R8G8B8", {"PostProcess/ColorInverse.mat", "Tint.mat"});
    ASSERT_EQ(chain.passes.size(), 2u);
    accuracy::ChainReference ref(references, registries, 0);
    EXPECT_EQ(ref.missingReferences(chain), std::vector<std::string>{"Tint"});
    Diagnostics d;
    const std::optional<plan::ChainPlan> plan =
        plan::planChain(chain, input.width, input.height, image::Encoding::Srgb, {}, d);
    ASSERT_TRUE(plan);
    EXPECT_FALSE(ref.run(chain, *plan, input, d));
    EXPECT_EQ(test::countCode(d, "PPR020"), 1u);
}

} // namespace
