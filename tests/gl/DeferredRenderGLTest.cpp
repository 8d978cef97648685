// The deferred passes against float64 formulas: Blinn-Phong under a point light, the GPU log-average
// reduction on odd and extreme sizes, eye adaptation against its closed form, the three fog modes at known
// depths, the GBuffer's normals of a sphere, and finiteness everywhere.
#include "DeferredHarness.h"
#include "GlHarness.h"
#include "gpu/ImageTransfer.h"
#include "hdr/EndHdrStage.h"
#include "hdr/LuminanceReduction.h"
#include "math/Adaptation.h"
#include "math/Fog.h"
#include "math/Luminance.h"
#include "math/NormalEncoding.h"
#include "scene/PbrMapping.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <limits>
#include <random>

namespace ppfx::test {
namespace {

using deferred::Scene;

constexpr int kSize = 64;
constexpr float kMag = 3.0f;

struct PointLightCase {
    glm::vec3 position;
    glm::vec3 colour;
    float intensity;
    float range;
    bool linear; // the original's attenuation instead of glTF's
};

Scene planeUnderLight(const PointLightCase& c, const deferred::SceneMaterial& m) {
    Scene::Parts parts;
    parts.materials.push_back(m);
    parts.instances.push_back(instanceOf(quadGeometry({0, 0, 0}, {10, 0, 0}, {0, 10, 0}), 0));
    deferred::SceneLight l;
    l.type = deferred::LightType::Point;
    l.position = c.position;
    l.colour = c.colour;
    l.intensity = c.intensity;
    l.range = c.range;
    l.world = glm::translate(glm::mat4(1.0f), c.position);
    parts.lights.push_back(l);
    return Scene(std::move(parts));
}

// The expected radiance of plane pixel (i, j) seen by the orthographic camera, in float64.
glm::dvec3 blinnPhong(int i, int j, const PointLightCase& c, const deferred::SceneMaterial& m) {
    const glm::dvec3 p((2.0 * (i + 0.5) / kSize - 1.0) * kMag, (2.0 * (j + 0.5) / kSize - 1.0) * kMag, 0.0);
    const glm::dvec3 n(0, 0, 1);
    const glm::dvec3 v(0, 0, 1); // orthographic: the same view direction everywhere
    const glm::dvec3 lv = glm::dvec3(c.position) - p;
    const double d = glm::length(lv);
    if (c.range > 0.0f && d > c.range) {
        return glm::dvec3(0.0);
    }
    const glm::dvec3 l = lv / d;
    double attenuation = 0.0;
    if (c.linear) {
        attenuation = c.range > 0.0f ? std::clamp(1.0 - d / c.range, 0.0, 1.0) : 1.0;
    } else {
        attenuation = 1.0 / (d * d);
        if (c.range > 0.0f) {
            const double q = d / c.range;
            const double w = std::clamp(1.0 - q * q * q * q, 0.0, 1.0);
            attenuation *= w * w;
        }
    }
    const double ndotl = glm::dot(n, l);
    if (ndotl <= 0.0) {
        return glm::dvec3(0.0);
    }
    const glm::dvec3 h = glm::normalize(l + v);
    const glm::dvec3 albedo = glm::dvec3(m.baseColour) * (1.0 - m.metallic);
    const glm::dvec3 spec =
        glm::mix(glm::dvec3(0.04), glm::dvec3(m.baseColour), static_cast<double>(m.metallic));
    const double e = deferred::specularExponentFromRoughness(m.roughness);
    const glm::dvec3 radiance = (ndotl * albedo + std::pow(std::max(glm::dot(n, h), 0.0), e) * spec) *
                                glm::dvec3(c.colour) * static_cast<double>(c.intensity) * attenuation;
    return radiance;
}

void checkPointLight(const PointLightCase& c, const deferred::SceneMaterial& m) {
    const Scene scene = planeUnderLight(c, m);
    const std::string passes = std::string("<Pass Type=\"GBuffer\"/><Pass Type=\"Lighting\"") +
                               (c.linear ? " Attenuation=\"Linear\"" : "") + "/>";
    auto run =
        renderScene(scene, srText(passes), kSize, kSize, orthoCameraDown({0, 0, 10}, kMag, 0.1f, 20.0f));
    ASSERT_TRUE(run);
    double worst = 0.0;
    double peak = 0.0;
    for (int j = 0; j < kSize; ++j) {
        for (int i = 0; i < kSize; ++i) {
            const glm::dvec3 want = blinnPhong(i, j, c, m);
            const reference::Rgba& got = run->image.at(i, j);
            for (int k = 0; k < 3; ++k) {
                peak = std::max(peak, want[k]);
                worst = std::max(worst, std::abs(got[k] - want[k]) / std::max(want[k], 1e-3));
            }
        }
    }
    // Float arithmetic and an FP32 GBuffer: the relative error stays at a few float ulps times the
    // specular exponent's amplification.
    EXPECT_LT(worst, 2e-4) << "peak radiance " << peak;
    EXPECT_GT(peak, 0.1);
    std::printf("[  error   ] point light (%s, range %g): max relative error %.3g\n",
                c.linear ? "linear" : "inverse square", c.range, worst);
}

TEST(DeferredLighting, PointLightOnAPlaneMatchesBlinnPhongInFloat64) {
    const deferred::SceneMaterial m = pbrMaterial({0.8f, 0.6f, 0.4f}, 0.0f, 0.5f);
    checkPointLight({{0.5f, -0.3f, 2.0f}, {1.0f, 0.9f, 0.8f}, 5.0f, 0.0f, false}, m);
    checkPointLight({{-1.0f, 0.7f, 1.5f}, {0.2f, 0.4f, 1.0f}, 3.0f, 4.0f, false}, m);
    checkPointLight({{0.5f, 0.5f, 1.0f}, {1.0f, 1.0f, 1.0f}, 1.0f, 3.0f, true}, m);
    checkPointLight({{0.2f, -0.4f, 0.8f}, {1.0f, 0.5f, 0.2f}, 2.0f, 0.0f, false},
                    pbrMaterial({0.9f, 0.7f, 0.3f}, 1.0f, 0.3f));
}

TEST(DeferredLighting, LightsBehindTheSurfaceAddNothing) {
    const deferred::SceneMaterial m = pbrMaterial({0.8f, 0.8f, 0.8f}, 0.0f, 0.2f);
    const Scene scene = planeUnderLight({{0.0f, 0.0f, -1.0f}, {1, 1, 1}, 10.0f, 0.0f, false}, m);
    auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/><Pass Type=\"Lighting\"/>"), kSize, kSize,
                           orthoCameraDown({0, 0, 10}, kMag, 0.1f, 20.0f));
    ASSERT_TRUE(run);
    for (const reference::Rgba& p : run->image.pixels) {
        ASSERT_EQ(p[0], 0.0);
        ASSERT_EQ(p[1], 0.0);
        ASSERT_EQ(p[2], 0.0);
    }
}

// ---- the log-average luminance reduction ----

image::Image hdrImage(int w, int h, unsigned seed, bool specials) {
    image::Image img = image::Image::allocate(w, h, 4, image::PixelType::F32, image::Encoding::Linear);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> logU(-8.0, 6.0);
    std::uniform_int_distribution<int> pick(0, 40);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 3; ++c) {
                img.store(x, y, c, static_cast<float>(std::pow(10.0, logU(rng))));
            }
            img.store(x, y, 3, 1.0f);
            if (specials) {
                const int k = pick(rng);
                if (k == 0) {
                    img.store(x, y, 1, std::numeric_limits<float>::quiet_NaN());
                } else if (k == 1) {
                    img.store(x, y, 0, std::numeric_limits<float>::infinity());
                } else if (k == 2) {
                    img.store(x, y, 2, -50.0f); // negative luminance
                } else if (k == 3) {
                    img.store(x, y, 0, 1e30f); // finite, beyond FP16: measured as 65504
                }
            }
        }
    }
    return img;
}

TEST(DeferredLuminance, GpuReductionMatchesFloat64OnOddTinyAndExtremeSizes) {
    glContext();
    deferred::ShaderCache shaders(searchPaths());
    gpu::VertexArrayHandle vao = gpu::createVertexArray();
    const std::vector<std::pair<int, int>> sizes = {{1, 1}, {3, 1},   {1, 4097}, {4097, 1}, {2, 2},
                                                    {7, 5}, {33, 17}, {1023, 3}, {640, 359}};
    unsigned seed = 7;
    for (const auto& [w, h] : sizes) {
        for (bool specials : {false, true}) {
            const image::Image img = hdrImage(w, h, ++seed, specials);
            gpu::TextureHandle tex = gpu::uploadImage(img);
            deferred::LuminanceReduction reduction;
            Diagnostics diags;
            ASSERT_TRUE(reduction.create(w, h, false, shaders, diags)) << formatDiagnostics(diags);
            const deferred::LogAverageLuminance got =
                reduction.measure(tex.get(), {0.2125f, 0.7154f, 0.0721f}, vao.get());
            const reference::RefImage ref = reference::fromImage(img);
            const deferred::LogAverageLuminance want = deferred::logAverageLuminance(ref);
            const deferred::LogAverageLuminance sim = deferred::reduceLogLuminanceLikeGpu(ref);
            SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) +
                         (specials ? " with NaN/Inf/negative" : ""));
            EXPECT_EQ(got.counted, want.counted);
            EXPECT_EQ(got.excludedNonFinite, want.excludedNonFinite);
            EXPECT_EQ(got.excludedNegative, want.excludedNegative);
            EXPECT_EQ(got.counted + got.excludedNonFinite + got.excludedNegative,
                      static_cast<std::uint64_t>(w) * h);
            // The log mean of values spanning 14 decades, accumulated in float: within 2e-5 of float64.
            EXPECT_NEAR(got.logMean, want.logMean, 2e-5);
            EXPECT_NEAR(got.logMean, sim.logMean, 1e-5);
            EXPECT_NEAR(got.average / want.average, 1.0, 3e-5);
        }
    }
}

// ---- eye adaptation over frames ----

image::Image constantImage(int w, int h, float v) {
    image::Image img = image::Image::allocate(w, h, 4, image::PixelType::F32, image::Encoding::Linear);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 4; ++c) {
                img.store(x, y, c, c == 3 ? 1.0f : v);
            }
        }
    }
    return img;
}

TEST(DeferredAdaptation, FollowsThePattanaikClosedFormOverFrames) {
    glContext();
    deferred::ShaderCache shaders(searchPaths());
    gpu::VertexArrayHandle vao = gpu::createVertexArray();
    const int w = 17;
    const int h = 9;
    for (double tau : {0.5, 2.0, 0.05}) {
        deferred::EndHdrSettings s;
        s.bloom = false;
        s.tau = tau;
        deferred::EndHdrStage stage;
        Diagnostics diags;
        ASSERT_TRUE(stage.create(w, h, s, shaders, diags)) << formatDiagnostics(diags);
        deferred::RenderTarget out = deferred::RenderTarget::create(w, h, GL_RGBA16F);
        gpu::TextureHandle dark = gpu::uploadImage(constantImage(w, h, 0.01f));
        gpu::TextureHandle bright = gpu::uploadImage(constantImage(w, h, 4.0f));
        const double dt = 1.0 / 30.0;
        const deferred::EndHdrFrame first = stage.render(dark.get(), out, dt, vao.get());
        EXPECT_NEAR(first.adapted / first.measured.average, 1.0, 1e-12) << "the first frame adapts at once";
        deferred::EndHdrFrame f{};
        const int frames = 45;
        for (int i = 0; i < frames; ++i) {
            f = stage.render(bright.get(), out, dt, vao.get());
        }
        const double want =
            deferred::adaptLuminanceOverFrames(first.measured.average, f.measured.average, dt, frames, tau);
        EXPECT_NEAR(f.adapted / want, 1.0, 1e-9) << "tau " << tau;
        // Monotone approach, never past the target.
        EXPECT_LE(f.adapted, f.measured.average * (1.0 + 1e-12));
        EXPECT_GT(f.adapted, first.measured.average);
    }
}

// ---- fog at known depths ----

TEST(DeferredFog, EachModeMatchesTheFormulaAtKnownDepths) {
    // Four black quads facing the camera at view depths 2, 5, 10 and 20 (one per quarter of the image), far
    // plane 40: the fog pass alone writes (1 - f) * FogColor onto black.
    const float depths[4] = {2.0f, 5.0f, 10.0f, 20.0f};
    Scene::Parts parts;
    parts.materials.push_back(pbrMaterial({0, 0, 0}, 0.0f, 1.0f));
    for (int q = 0; q < 4; ++q) {
        const float cx = (q % 2 == 0 ? -1.5f : 1.5f);
        const float cy = (q / 2 == 0 ? -1.5f : 1.5f);
        parts.instances.push_back(
            instanceOf(quadGeometry({cx, cy, 30.0f - depths[q]}, {1.5f, 0, 0}, {0, 1.5f, 0}), 0));
    }
    const Scene scene(std::move(parts));
    const deferred::SceneCamera cam = orthoCameraDown({0, 0, 30}, 3.0f, 0.5f, 40.0f);
    struct ModeCase {
        const char* name;
        deferred::FogMode mode;
        const char* params;
    };
    const ModeCase modes[] = {
        {"Linear", deferred::FogMode::Linear,
         "<Float Name=\"FogStart\">0.1</Float><Float Name=\"FogEnd\">0.6</Float>"},
        {"Exponential", deferred::FogMode::Exponential, "<Float Name=\"FogDensity\">2.5</Float>"},
        {"Exponential2", deferred::FogMode::ExponentialSquared, "<Float Name=\"FogDensity\">3</Float>"},
    };
    for (const ModeCase& mc : modes) {
        const std::string passes = std::string("<Pass Type=\"GBuffer\"/><Pass Type=\"DepthFog\" Mode=\"") +
                                   mc.name + "\"><Float4 Name=\"FogColor\">1 0.5 0.25 1</Float4>" +
                                   mc.params + "</Pass>";
        auto run = renderScene(scene, srText(passes), kSize, kSize, cam);
        ASSERT_TRUE(run);
        deferred::FogParams fp;
        fp.mode = mc.mode;
        fp.start = 0.1;
        fp.end = 0.6;
        fp.density = mc.mode == deferred::FogMode::Exponential ? 2.5 : 3.0;
        for (int q = 0; q < 4; ++q) {
            const int i = q % 2 == 0 ? kSize / 4 : 3 * kSize / 4;
            const int j = q / 2 == 0 ? kSize / 4 : 3 * kSize / 4;
            const double f = deferred::fogFactor(deferred::normaliseFogDepth(depths[q], 40.0), fp);
            const reference::Rgba& got = run->image.at(i, j);
            SCOPED_TRACE(std::string(mc.name) + " depth " + std::to_string(depths[q]));
            EXPECT_NEAR(got[0], 1.0 - f, 2e-6);
            EXPECT_NEAR(got[1], 0.5 * (1.0 - f), 2e-6);
            EXPECT_NEAR(got[2], 0.25 * (1.0 - f), 2e-6);
        }
        // The sky between the quads is not there (the camera sees only quads), so check the depths vary:
        EXPECT_NE(run->image.at(kSize / 4, kSize / 4)[0], run->image.at(3 * kSize / 4, 3 * kSize / 4)[0]);
    }
}

TEST(DeferredFog, TheBackgroundGetsNoFogAndExtremeDensitiesStayFinite) {
    Scene::Parts parts;
    parts.materials.push_back(pbrMaterial({0, 0, 0}, 0.0f, 1.0f));
    parts.instances.push_back(
        instanceOf(quadGeometry({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 0)); // the centre only
    const Scene scene(std::move(parts));
    for (const char* density : {"0", "1e30", "-5", "1e-30"}) {
        const std::string passes = std::string("<Pass Type=\"GBuffer\"/><Pass Type=\"DepthFog\">") +
                                   "<Float Name=\"FogDensity\">" + density + "</Float></Pass>";
        auto run = renderScene(scene, srText(passes, "FP16"), kSize, kSize,
                               orthoCameraDown({0, 0, 5}, 3.0f, 0.1f, 10.0f));
        ASSERT_TRUE(run);
        EXPECT_TRUE(allFinite(run->image)) << density;
        EXPECT_EQ(run->image.at(0, 0)[0], 0.0) << "background fogged at density " << density;
    }
}

// ---- the GBuffer ----

TEST(DeferredGBuffer, SphereNormalsDecodeToTheAnalyticNormalAndTheBackgroundToAFiniteOne) {
    Scene::Parts parts;
    parts.materials.push_back(pbrMaterial({0.5f, 0.5f, 0.5f}, 0.0f, 0.5f));
    parts.instances.push_back(instanceOf(sphereGeometry(1.0f, 96, 192), 0));
    const Scene scene(std::move(parts));
    const int n = 96;
    for (const char* precision : {"FP16", "FP32"}) {
        auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/>", precision), n, n,
                               orthoCameraDown({0, 0, 5}, 1.2f, 0.1f, 10.0f), 1, 25.0, {"Normals"});
        ASSERT_TRUE(run);
        const reference::RefImage rt1 = readGBuffer(*run->renderer, 1);
        double worstDeg = 0.0;
        int surface = 0;
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                const reference::Rgba& t = rt1.at(i, j);
                const glm::dvec3 dec = deferred::decodeNormal({t[0], t[1]});
                ASSERT_TRUE(std::isfinite(dec.x) && std::isfinite(dec.y) && std::isfinite(dec.z));
                const double x = (2.0 * (i + 0.5) / n - 1.0) * 1.2;
                const double y = (2.0 * (j + 0.5) / n - 1.0) * 1.2;
                const double r2 = x * x + y * y;
                if (r2 > 0.9 || t[2] <= 0.0) {
                    continue; // near the silhouette the tessellation differs from the sphere
                }
                ++surface;
                const glm::dvec3 want(x, y, std::sqrt(1.0 - r2));
                const double c = std::clamp(glm::dot(dec, want), -1.0, 1.0);
                worstDeg = std::max(worstDeg, std::acos(c) * 180.0 / 3.14159265358979);
                // Depth: the camera at z = 5, the sphere's surface at z = sqrt(1 - r^2).
                EXPECT_NEAR(t[2], 5.0 - want.z, std::string(precision) == "FP16" ? 4e-3 : 2e-3);
            }
        }
        EXPECT_GT(surface, n * n / 3);
        // The tessellation's facets (96 rings) bound the angle, not the encoding.
        EXPECT_LT(worstDeg, 0.5) << precision;
        std::printf("[  error   ] sphere normals, %s GBuffer: worst %.3f degrees over %d pixels\n", precision,
                    worstDeg, surface);
    }
}

} // namespace
} // namespace ppfx::test
