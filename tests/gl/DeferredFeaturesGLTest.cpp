// Features of the GBuffer and lighting passes on exact in-memory scenes (64x64, orthographic camera looking
// down -Z from z = 10 onto the plane z = 0): two-sided materials and back-face culling, alpha MASK and the
// BLEND screen door, the stencil protocol between GBuffer and Ambient (with and without NoStencil), a
// directional light and a smooth spot cone against float64 formulas, emissive colour and glow in RT3, a
// tangent-space normal map's tilt along the tangent frame, and finiteness with degenerate geometry.
#include "DeferredHarness.h"
#include "GlHarness.h"
#include "math/NormalEncoding.h"
#include "scene/PbrMapping.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace ppfx::test {
namespace {

using deferred::Scene;

constexpr int kSize = 64;
constexpr float kMag = 3.0f; // the view covers [-3, 3]^2 of the plane z = 0
constexpr double kPi = 3.14159265358979323846;

deferred::SceneCamera topCamera() {
    return orthoCameraDown({0, 0, 10}, kMag, 0.1f, 20.0f);
}

// The world point on z = 0 at the centre of pixel (i, j), j counted from the bottom (as RefImage rows).
glm::dvec3 pixelWorld(int i, int j) {
    return {(2.0 * (i + 0.5) / kSize - 1.0) * kMag, (2.0 * (j + 0.5) / kSize - 1.0) * kMag, 0.0};
}

// The pixel column (or row) that contains world coordinate x (or y).
int pixelAt(double x) {
    return static_cast<int>(std::floor((x / kMag + 1.0) * 0.5 * kSize));
}

glm::dvec3 decodedNormal(const reference::Rgba& rt1) {
    return deferred::decodeNormal({rt1[0], rt1[1]});
}

double degreesBetween(const glm::dvec3& a, const glm::dvec3& b) {
    const double c = std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0);
    return std::acos(c) * 180.0 / kPi;
}

Scene oneQuad(std::shared_ptr<deferred::MeshGeometry> g, const deferred::SceneMaterial& m,
              std::vector<deferred::SceneTexture> textures = {},
              std::vector<deferred::SceneLight> lights = {}) {
    Scene::Parts parts;
    parts.source = "in-memory";
    parts.materials.push_back(m);
    parts.instances.push_back(instanceOf(std::move(g), 0));
    parts.textures = std::move(textures);
    parts.lights = std::move(lights);
    return Scene(std::move(parts));
}

// An RGBA8 texture whose texel (x, y) (top-down) is f(x, y), sampled nearest so every pixel of a view that
// maps texels 1:1 reads exactly one texel (the tests are about the GBuffer, not about filtering).
template <typename F>
deferred::SceneTexture rgba8Texture(int w, int h, bool colour, F f) {
    deferred::SceneTexture t;
    t.name = "test texture";
    t.image = image::Image::allocate(w, h, 4, image::PixelType::U8,
                                     colour ? image::Encoding::Srgb : image::Encoding::Linear);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const glm::vec4 v = f(x, y);
            for (int c = 0; c < 4; ++c) {
                t.image.store(x, y, c, v[c]);
            }
        }
    }
    t.sampler.minFilter = 0x2600; // GL_NEAREST
    t.sampler.magFilter = 0x2600;
    t.usedAsColour = colour;
    t.usedAsData = !colour;
    return t;
}

// ---- two-sided materials ----

TEST(DeferredFeatures, TwoSidedQuadSeenFromBehindIsDrawnFacingTheCameraAndSingleSidedIsCulled) {
    // cross(u, v) = cross(+Y, +X) = -Z: the quad's front faces away from the camera above it.
    const auto away = quadGeometry({0, 0, 0}, {0, 2, 0}, {2, 0, 0});
    const auto towards = quadGeometry({0, 0, 0}, {2, 0, 0}, {0, 2, 0});
    struct Case {
        const char* name;
        std::shared_ptr<deferred::MeshGeometry> geometry;
        bool doubleSided;
        bool drawn;
    };
    const Case cases[] = {
        {"two-sided from behind", away, true, true},
        {"two-sided from the front", towards, true, true},
        {"single-sided from behind", away, false, false},
        {"single-sided from the front (control)", towards, false, true},
    };
    const int c = kSize / 2;
    for (const Case& k : cases) {
        SCOPED_TRACE(k.name);
        deferred::SceneMaterial m = pbrMaterial({0.5f, 0.5f, 0.5f}, 0.0f, 0.5f);
        m.doubleSided = k.doubleSided;
        const Scene scene = oneQuad(k.geometry, m);
        auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/>"), kSize, kSize, topCamera(), 1, 25.0,
                               {"Normals"});
        ASSERT_TRUE(run);
        const reference::RefImage rt1 = readGBuffer(*run->renderer, 1);
        // The quad covers [-2, 2]^2: the centre pixel is on it, the corner pixel (-2.95, -2.95) is not.
        EXPECT_EQ(rt1.at(0, 0)[2], 0.0);
        if (!k.drawn) {
            for (const reference::Rgba& p : rt1.pixels) {
                ASSERT_EQ(p[2], 0.0) << "a culled back face wrote depth";
            }
            continue;
        }
        // Depth 10 (the camera at z = 10, the quad at 0), exact up to float32 interpolation.
        EXPECT_NEAR(rt1.at(c, c)[2], 10.0, 1e-5);
        const glm::dvec3 n = decodedNormal(rt1.at(c, c));
        // The flipped normal of the back face is exactly +Z in view space: encoded (0.5, 0.5), decoded
        // (0, 0, 1) with no rounding at all in FP32; 1e-6 only absorbs float-to-double noise.
        EXPECT_GT(n.z, 1.0 - 1e-6) << "normal " << n.x << " " << n.y << " " << n.z;
    }
}

// ---- alpha ----

TEST(DeferredFeatures, AlphaMaskCutsTheTransparentHalfAndBlendDithersTheRightFraction) {
    // The quad covers the view exactly and the 64x64 texture maps 1:1 onto the 64x64 pixels (u grows with
    // x): pixel column i reads texel column i, so the cut must fall exactly between columns 31 and 32.
    const auto full = quadGeometry({0, 0, 0}, {kMag, 0, 0}, {0, kMag, 0});
    {
        std::vector<deferred::SceneTexture> tex = {rgba8Texture(kSize, kSize, true, [](int x, int) {
            return glm::vec4(1.0f, 1.0f, 1.0f, x < kSize / 2 ? 0.0f : 1.0f);
        })};
        deferred::SceneMaterial m = pbrMaterial({1.0f, 1.0f, 1.0f}, 0.0f, 0.5f);
        m.diffuseMap = {0, true, 1.0f};
        m.alphaMode = deferred::AlphaMode::Mask;
        m.alphaCutoff = 0.5f;
        const Scene scene = oneQuad(full, m, tex);
        auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/>"), kSize, kSize, topCamera(), 1, 25.0,
                               {"Depth"});
        ASSERT_TRUE(run);
        const reference::RefImage rt1 = readGBuffer(*run->renderer, 1);
        int wrong = 0;
        for (int j = 0; j < kSize; ++j) {
            for (int i = 0; i < kSize; ++i) {
                const bool surface = rt1.at(i, j)[2] > 0.0;
                wrong += surface != (i >= kSize / 2) ? 1 : 0;
            }
        }
        EXPECT_EQ(wrong, 0) << "pixels on the wrong side of the alpha cut";
        // A discarded fragment must not mark the stencil either: Ambient leaves the cut half exactly 0.
        auto lit = renderScene(scene,
                               srText("<Pass Type=\"GBuffer\"/><Pass Type=\"Ambient\"><Float3 "
                                      "Name=\"AmbientColor\">1 1 1</Float3></Pass>"),
                               kSize, kSize, topCamera());
        ASSERT_TRUE(lit);
        int litWrong = 0;
        for (int j = 0; j < kSize; ++j) {
            for (int i = 0; i < kSize; ++i) {
                const double r = lit->image.at(i, j)[0];
                litWrong += (i < kSize / 2 ? r != 0.0 : r != 1.0) ? 1 : 0;
            }
        }
        EXPECT_EQ(litWrong, 0) << "ambient drawn where the mask cut the surface (or not where it kept it)";
    }
    for (const float alpha : {0.5f, 0.25f}) {
        SCOPED_TRACE("BLEND alpha " + std::to_string(alpha));
        deferred::SceneMaterial m = pbrMaterial({1.0f, 1.0f, 1.0f}, 0.0f, 0.5f);
        m.baseColour.a = alpha;
        m.opacity = alpha;
        m.alphaMode = deferred::AlphaMode::Blend;
        const Scene scene = oneQuad(full, m);
        auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/>"), kSize, kSize, topCamera(), 1, 25.0,
                               {"Depth"});
        ASSERT_TRUE(run);
        const reference::RefImage rt1 = readGBuffer(*run->renderer, 1);
        int covered = 0;
        int worstTile = 0; // largest deviation of an 8x8 tile's count from alpha * 64
        for (int tj = 0; tj < kSize; tj += 8) {
            for (int ti = 0; ti < kSize; ti += 8) {
                int tile = 0;
                for (int j = tj; j < tj + 8; ++j) {
                    for (int i = ti; i < ti + 8; ++i) {
                        tile += rt1.at(i, j)[2] > 0.0 ? 1 : 0;
                    }
                }
                covered += tile;
                worstTile = std::max(worstTile, std::abs(tile - static_cast<int>(alpha * 64.0f)));
            }
        }
        const double fraction = static_cast<double>(covered) / (kSize * kSize);
        std::printf(
            "[  error   ] BLEND alpha %.2f: %.2f %% of the pixels covered, worst 8x8 tile off by %d\n", alpha,
            100.0 * fraction, worstTile);
        // A 4x4 ordered dither keeps exactly alpha of every 4x4 block; +-5 % accepts any pattern of that
        // density but not one whose thresholds are off by a level (1/16 = 6.25 %).
        EXPECT_NEAR(fraction, alpha, 0.05);
        // Spread evenly, not in blocks: every 8x8 tile within 8 pixels (1/8) of its share.
        EXPECT_LE(worstTile, 8);
    }
}

// ---- the stencil protocol between GBuffer and Ambient ----

TEST(DeferredFeatures, AmbientCoversExactlyTheGeometryWithAndWithoutTheStencil) {
    const deferred::SceneMaterial m = pbrMaterial({0.8f, 0.6f, 0.4f}, 0.0f, 0.5f);
    const Scene scene = oneQuad(quadGeometry({0, 0, 0}, {1.5f, 0, 0}, {0, 1.5f, 0}), m);
    const std::string ambient = "<Float3 Name=\"AmbientColor\">1 1 1</Float3>";
    struct Variant {
        const char* name;
        const char* gbufferFlags;
        const char* ambientFlags;
    };
    const Variant variants[] = {
        {"stencil", "", ""},
        {"NoStencil on both", " Flags=\"NoStencil\"", " Flags=\"NoStencil\""},
        {"NoStencil on GBuffer only", " Flags=\"NoStencil\"", ""},
        {"NoStencil on Ambient only", "", " Flags=\"NoStencil\""},
    };
    std::optional<reference::RefImage> first;
    for (const Variant& v : variants) {
        SCOPED_TRACE(v.name);
        const std::string passes = std::string("<Pass Type=\"GBuffer\"") + v.gbufferFlags +
                                   "/><Pass Type=\"Ambient\"" + v.ambientFlags + ">" + ambient + "</Pass>";
        auto run = renderScene(scene, srText(passes), kSize, kSize, topCamera(), 1, 25.0, {"Depth"});
        ASSERT_TRUE(run);
        const reference::RefImage rt1 = readGBuffer(*run->renderer, 1);
        int covered = 0;
        for (int j = 0; j < kSize; ++j) {
            for (int i = 0; i < kSize; ++i) {
                const reference::Rgba& p = run->image.at(i, j);
                if (rt1.at(i, j)[2] > 0.0) {
                    ++covered;
                    // ambient 1 * albedo (base colour, metallic 0) * AO 1: float products by 1, exact.
                    ASSERT_EQ(p[0], static_cast<double>(m.diffuseColour.r)) << i << "," << j;
                    ASSERT_EQ(p[1], static_cast<double>(m.diffuseColour.g)) << i << "," << j;
                    ASSERT_EQ(p[2], static_cast<double>(m.diffuseColour.b)) << i << "," << j;
                    ASSERT_EQ(p[3], 1.0) << i << "," << j;
                } else {
                    // No environment: the background keeps the frame's clear, exactly 0.
                    ASSERT_EQ(p[0], 0.0) << i << "," << j;
                    ASSERT_EQ(p[1], 0.0) << i << "," << j;
                    ASSERT_EQ(p[2], 0.0) << i << "," << j;
                    ASSERT_EQ(p[3], 0.0) << i << "," << j;
                }
            }
        }
        // The quad spans [-1.5, 1.5]^2, a 32x32 pixel square (its edges lie on pixel boundaries, so the
        // rasterizer's tie rule decides one row and column either way).
        EXPECT_GE(covered, 31 * 31);
        EXPECT_LE(covered, 33 * 33);
        if (!first) {
            first = run->image;
        } else {
            EXPECT_TRUE(first->pixels == run->image.pixels) << "differs from the stencil variant";
        }
    }
}

// ---- lights against float64 ----

// Blinn-Phong as Lighting.frag computes it, in float64, for an orthographic view (V = +Z) of the plane
// z = 0 (N = +Z) with the unit light vector L and the irradiance E (attenuation and cone included).
glm::dvec3 blinnPhong(const deferred::SceneMaterial& m, const glm::dvec3& L, const glm::dvec3& E) {
    const glm::dvec3 N(0, 0, 1);
    const glm::dvec3 V(0, 0, 1);
    const double ndotl = glm::dot(N, L);
    if (ndotl <= 0.0) {
        return glm::dvec3(0.0);
    }
    const glm::dvec3 H = glm::normalize(L + V);
    const double e = deferred::specularExponentFromRoughness(m.roughness);
    const glm::dvec3 spec = glm::dvec3(m.specularColour) * std::pow(std::max(glm::dot(N, H), 0.0), e);
    return (ndotl * glm::dvec3(m.diffuseColour) + spec) * E;
}

double smoothstep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

TEST(DeferredFeatures, DirectionalLightAtSixtyDegreesGivesCosineTimesAlbedoPlusBlinnPhong) {
    const deferred::SceneMaterial m = pbrMaterial({0.8f, 0.6f, 0.4f}, 0.0f, 0.5f);
    const double a = 60.0 * kPi / 180.0;
    deferred::SceneLight l;
    l.type = deferred::LightType::Directional;
    l.colour = {1.0f, 0.9f, 0.8f};
    l.intensity = 2.0f;
    // Shining down and towards -X, 60 degrees from the plane's normal: L = (sin 60, 0, cos 60).
    l.direction = glm::vec3(static_cast<float>(-std::sin(a)), 0.0f, static_cast<float>(-std::cos(a)));
    l.position = {0, 0, 5};
    l.world = glm::translate(glm::mat4(1.0f), l.position);
    const Scene scene = oneQuad(quadGeometry({0, 0, 0}, {10, 0, 0}, {0, 10, 0}), m, {}, {l});
    auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/><Pass Type=\"Lighting\"/>"), kSize, kSize,
                           topCamera());
    ASSERT_TRUE(run);
    const glm::dvec3 E = glm::dvec3(l.colour) * static_cast<double>(l.intensity);
    const glm::dvec3 want = blinnPhong(m, -glm::normalize(glm::dvec3(l.direction)), E);
    double worst = 0.0;
    for (const reference::Rgba& p : run->image.pixels) {
        for (int c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(p[static_cast<std::size_t>(c)] - want[c]) / want[c]);
        }
    }
    std::printf(
        "[  error   ] directional light at 60 degrees: max relative error %.3g (want %.6f %.6f %.6f)\n",
        worst, want.r, want.g, want.b);
    // FP32 GBuffer and image: a few float ulps (1e-7) through cos, normalize and pow(., 30), whose relative
    // error is 30x that of N.H but weighs 1e-3 of the total: 1e-4 leaves a wide margin for other drivers.
    EXPECT_LT(worst, 1e-4);

    // Without the specular term the result is the cosine law alone: albedo * cos 60 * E.
    auto diffuse =
        renderScene(scene, srText("<Pass Type=\"GBuffer\"/><Pass Type=\"Lighting\" Flags=\"NoSpecular\"/>"),
                    kSize, kSize, topCamera());
    ASSERT_TRUE(diffuse);
    double worstDiffuse = 0.0;
    for (const reference::Rgba& p : diffuse->image.pixels) {
        for (int c = 0; c < 3; ++c) {
            const double w = static_cast<double>(m.diffuseColour[c]) * 0.5 * E[c];
            worstDiffuse = std::max(worstDiffuse, std::abs(p[static_cast<std::size_t>(c)] - w) / w);
        }
    }
    std::printf("[  error   ] directional light at 60 degrees, NoSpecular: max relative error %.3g\n",
                worstDiffuse);
    // Only normalize, one dot product and two products remain (the float direction's own rounding moves
    // cos 60 by ~1e-7): 1e-5.
    EXPECT_LT(worstDiffuse, 1e-5);
}

TEST(DeferredFeatures, SpotConeIsZeroOutsideFullInsideAndSmoothstepBetween) {
    const deferred::SceneMaterial m = pbrMaterial({0.8f, 0.6f, 0.4f}, 0.0f, 0.5f);
    deferred::SceneLight l;
    l.type = deferred::LightType::Spot;
    l.colour = {1.0f, 1.0f, 1.0f};
    l.intensity = 4.0f;
    l.innerConeAngle = static_cast<float>(20.0 * kPi / 180.0);
    l.outerConeAngle = static_cast<float>(35.0 * kPi / 180.0);
    l.position = {0.0f, 0.0f, 2.0f};
    l.direction = {0.0f, 0.0f, -1.0f}; // straight down onto the plane
    l.world = glm::translate(glm::mat4(1.0f), l.position);
    const Scene scene = oneQuad(quadGeometry({0, 0, 0}, {10, 0, 0}, {0, 10, 0}), m, {}, {l});
    auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/><Pass Type=\"Lighting\"/>"), kSize, kSize,
                           topCamera());
    ASSERT_TRUE(run);
    const double cosOuter = std::cos(static_cast<double>(l.outerConeAngle));
    const double cosInner = std::cos(static_cast<double>(l.innerConeAngle));
    struct Expected {
        glm::dvec3 value;
        double cone;
        double cosTheta;
    };
    auto expected = [&](int i, int j) {
        const glm::dvec3 lv = glm::dvec3(l.position) - pixelWorld(i, j);
        const double d = glm::length(lv);
        const glm::dvec3 L = lv / d;
        const double cosTheta = glm::dot(-L, glm::dvec3(l.direction));
        const double cone = smoothstep(cosOuter, cosInner, cosTheta);
        const glm::dvec3 E = glm::dvec3(l.colour) * static_cast<double>(l.intensity) / (d * d) * cone;
        return Expected{blinnPhong(m, L, E), cone, cosTheta};
    };
    double peak = 0.0;
    for (int j = 0; j < kSize; ++j) {
        for (int i = 0; i < kSize; ++i) {
            peak = std::max(peak, expected(i, j).value.r);
        }
    }
    double worst = 0.0; // in units of the tolerance below
    for (int j = 0; j < kSize; ++j) {
        for (int i = 0; i < kSize; ++i) {
            const Expected e = expected(i, j);
            for (int c = 0; c < 3; ++c) {
                // Relative 1e-4 as for the directional light, plus 1e-5 of the peak: near the outer edge
                // smoothstep's slope (up to 1.5 / (cos 20 - cos 35) = 12) turns the float32 rounding of
                // cos theta (6e-8) into an absolute error of ~1e-6 of the local irradiance.
                const double tol = 1e-4 * e.value[c] + 1e-5 * peak;
                worst = std::max(
                    worst, std::abs(run->image.at(i, j)[static_cast<std::size_t>(c)] - e.value[c]) / tol);
            }
        }
    }
    std::printf("[  error   ] spot light over the plane: worst error %.3g of the tolerance (peak %.4f)\n",
                worst, peak);
    EXPECT_LT(worst, 1.0) << "in units of the tolerance";
    // Three sample points, one per region of the cone (the light at height 2: the inner cone reaches radius
    // 2 tan 20 = 0.73, the outer 2 tan 35 = 1.40).
    struct Sample {
        const char* region;
        double x;
    };
    const Sample samples[] = {{"inside the inner cone", 0.0}, {"between the cones", 1.05}, {"outside", 2.5}};
    const int row = kSize / 2;
    for (const Sample& s : samples) {
        const int i = pixelAt(s.x);
        const Expected e = expected(i, row);
        const reference::Rgba& got = run->image.at(i, row);
        std::printf("[  error   ] spot %s (pixel %d, cos theta %.6f): cone %.6f, got %.7g want %.7g\n",
                    s.region, i, e.cosTheta, e.cone, got[0], e.value.r);
        SCOPED_TRACE(s.region);
        if (std::string(s.region) == "outside") {
            ASSERT_LT(e.cosTheta, cosOuter);
            // Rejected by the shader: nothing is added, the image keeps its clear exactly.
            EXPECT_EQ(got[0], 0.0);
            EXPECT_EQ(got[1], 0.0);
            EXPECT_EQ(got[2], 0.0);
        } else {
            if (std::string(s.region) == "inside the inner cone") {
                ASSERT_GT(e.cosTheta, cosInner);
                EXPECT_EQ(e.cone, 1.0);
            } else {
                ASSERT_GT(e.cone, 0.05);
                ASSERT_LT(e.cone, 0.95);
            }
            EXPECT_NEAR(got[0] / e.value.r, 1.0, 1e-4);
        }
    }
    // Everything outside the outer cone is exactly 0 (far from the edge, where float32 could decide either
    // way).
    for (int j = 0; j < kSize; ++j) {
        for (int i = 0; i < kSize; ++i) {
            const Expected e = expected(i, j);
            if (e.cosTheta < cosOuter - 1e-5) {
                ASSERT_EQ(run->image.at(i, j)[0], 0.0) << i << "," << j;
            }
        }
    }
}

// ---- emissive ----

// ---- projective lights ----

// A projected slide: its left half red, its right half green (sRGB 255 = linear 1); the light's colour is
// multiplied by the texel its frustum (spot) or its lat-long directions (point) map to the surface point.
TEST(DeferredFeatures, ProjectiveSpotAndPointLightsColourTheSurfaceByTheirTexture) {
    const deferred::SceneMaterial m = pbrMaterial({0.8f, 0.8f, 0.8f}, 0.0f, 1.0f);
    std::vector<deferred::SceneTexture> tex = {rgba8Texture(
        16, 1, true, [](int x, int) { return x < 8 ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 1, 0, 1); })};
    for (deferred::LightType type : {deferred::LightType::Spot, deferred::LightType::Point}) {
        deferred::SceneLight l;
        l.type = type;
        l.intensity = 10.0f;
        l.innerConeAngle = 0.7f;
        l.outerConeAngle = 0.78f;
        l.position = {0.0f, 0.0f, 5.0f};
        l.direction = {0.0f, 0.0f, -1.0f};
        l.world = glm::translate(glm::mat4(1.0f), l.position);
        l.projectiveTexture = {0, true, 1.0f};
        const Scene scene = oneQuad(quadGeometry({0, 0, 0}, {10, 0, 0}, {0, 10, 0}), m, tex, {l});
        auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/><Pass Type=\"Lighting\"/>"), kSize,
                               kSize, topCamera());
        ASSERT_TRUE(run);
        const char* name = type == deferred::LightType::Spot ? "spot" : "point";
        // Two pixels mirrored about the light's axis, at world x = -+1.55. Spot: u = 0.5 -+ 1.55 / (2 * 5
        // tan(0.78)) = 0.34 / 0.66 (texels 5.5 and 10.5 of 16: red, green). Point: the lat-long u = 0.5 +
        // atan(x, -z) / 2pi = 0.452 / 0.548 (texels 7.2 and 8.8: red, green, even filtered).
        const reference::Rgba& left = run->image.at(15, kSize / 2);
        const reference::Rgba& right = run->image.at(kSize - 1 - 15, kSize / 2);
        EXPECT_GT(left[0], 0.05) << name;
        EXPECT_EQ(left[1], 0.0) << name;
        EXPECT_GT(right[1], 0.05) << name;
        EXPECT_EQ(right[0], 0.0) << name;
        EXPECT_EQ(left[2], 0.0) << name;
        // The same distance from the light: the texture changes only the colour, not the amount.
        EXPECT_NEAR(left[0], right[1], 1e-5 * left[0]) << name;
    }
}

TEST(DeferredFeatures, EmissiveColourAndGlowLandInRT3AndAmbientShowsThem) {
    deferred::SceneMaterial m = pbrMaterial({0.5f, 0.5f, 0.5f}, 0.0f, 0.5f);
    m.emissiveColour = {2.0f, 1.0f, 0.5f};
    m.glow = 0.75f;
    const Scene scene = oneQuad(quadGeometry({0, 0, 0}, {1.5f, 0, 0}, {0, 1.5f, 0}), m);
    auto run = renderScene(scene,
                           srText("<Pass Type=\"GBuffer\"/><Pass Type=\"Ambient\"><Float3 "
                                  "Name=\"AmbientColor\">0 0 0</Float3></Pass>"),
                           kSize, kSize, topCamera(), 1, 25.0, {"SelfIllumination", "Depth"});
    ASSERT_TRUE(run);
    EXPECT_TRUE(run->renderer->plan().runs("Ambient")) << "Ambient must run for the self-illumination alone";
    const reference::RefImage rt1 = readGBuffer(*run->renderer, 1);
    const reference::RefImage rt3 = readGBuffer(*run->renderer, 3);
    int covered = 0;
    for (int j = 0; j < kSize; ++j) {
        for (int i = 0; i < kSize; ++i) {
            const reference::Rgba& t = rt3.at(i, j);
            const reference::Rgba& p = run->image.at(i, j);
            if (rt1.at(i, j)[2] > 0.0) {
                ++covered;
                // Stored as given in an FP32 target; 2, 1, 0.5 and 0.75 are exact floats.
                ASSERT_EQ(t[0], 2.0);
                ASSERT_EQ(t[1], 1.0);
                ASSERT_EQ(t[2], 0.5);
                ASSERT_EQ(t[3], 0.75);
                // Ambient 0 * albedo + self-illumination: exactly the emissive colour.
                ASSERT_EQ(p[0], 2.0);
                ASSERT_EQ(p[1], 1.0);
                ASSERT_EQ(p[2], 0.5);
            } else {
                ASSERT_EQ(t[0] + t[1] + t[2] + t[3], 0.0) << "RT3 is cleared to 0 on the background";
                ASSERT_EQ(p[0] + p[1] + p[2], 0.0);
            }
        }
    }
    EXPECT_GE(covered, 31 * 31);
}

// ---- normal map ----

TEST(DeferredFeatures, ConstantNormalMapTiltsTheNormalTowardsTheTangentByItsAngle) {
    const double a = 30.0 * kPi / 180.0;
    // Tangent space (sin a, 0, cos a): tilted by a towards +X of tangent space, the tangent's direction.
    const glm::vec4 texel(static_cast<float>(0.5 + 0.5 * std::sin(a)), 0.5f,
                          static_cast<float>(0.5 + 0.5 * std::cos(a)), 1.0f);
    std::vector<deferred::SceneTexture> tex = {rgba8Texture(4, 4, false, [&](int, int) { return texel; })};
    // What the shader reads: the 8-bit texel values, expanded to [-1, 1].
    const deferred::SceneTexture& t = tex.front();
    const glm::dvec3 tn(2.0 * t.image.sample(0, 0, 0) - 1.0, 2.0 * t.image.sample(0, 0, 1) - 1.0,
                        2.0 * t.image.sample(0, 0, 2) - 1.0);

    deferred::SceneMaterial m = pbrMaterial({0.5f, 0.5f, 0.5f}, 0.0f, 0.5f);
    m.normalMap = {0, false, 1.0f};
    Scene::Parts parts;
    parts.source = "in-memory";
    parts.materials.push_back(m);
    parts.textures = tex;
    // Left: tangent +X (quadGeometry's tangent is u). Right: the same quad turned 90 degrees about Z, so its
    // tangent is +Y and its bitangent cross(N, T) = -X: the tilt must follow the tangent frame.
    const auto g = quadGeometry({0, 0, 0}, {1.2f, 0, 0}, {0, 1.2f, 0});
    parts.instances.push_back(instanceOf(g, 0, glm::translate(glm::mat4(1.0f), {-1.5f, 0, 0})));
    parts.instances.push_back(instanceOf(g, 0,
                                         glm::rotate(glm::translate(glm::mat4(1.0f), {1.5f, 0, 0}),
                                                     static_cast<float>(kPi / 2), {0.0f, 0.0f, 1.0f})));
    const Scene scene(std::move(parts));
    auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/>"), kSize, kSize, topCamera(), 1, 25.0,
                           {"Normals"});
    ASSERT_TRUE(run);
    const reference::RefImage rt1 = readGBuffer(*run->renderer, 1);
    struct Side {
        const char* name;
        double x;
        glm::dvec3 tangent;
        glm::dvec3 bitangent;
    };
    const Side sides[] = {{"tangent +X", -1.5, {1, 0, 0}, {0, 1, 0}},
                          {"tangent +Y", 1.5, {0, 1, 0}, {-1, 0, 0}}};
    const glm::dvec3 N(0, 0, 1);
    for (const Side& s : sides) {
        SCOPED_TRACE(s.name);
        const int i = pixelAt(s.x);
        const int j = kSize / 2;
        ASSERT_GT(rt1.at(i, j)[2], 0.0);
        const glm::dvec3 got = decodedNormal(rt1.at(i, j));
        const glm::dvec3 exact = glm::normalize(tn.x * s.tangent + tn.y * s.bitangent + tn.z * N);
        const glm::dvec3 nominal = std::sin(a) * s.tangent + std::cos(a) * N;
        const double tilt = degreesBetween(got, N);
        const double offNominal = degreesBetween(got, nominal);
        const double offExact = degreesBetween(got, exact);
        std::printf(
            "[  error   ] normal map, %s: tilt %.3f degrees (want 30), %.3f from nominal, %.4f from the "
            "8-bit texel's normal\n",
            s.name, tilt, offNominal, offExact);
        // 8-bit texels put the nominal normal up to 0.3 degrees off (0.5 is not a byte: 128/255 tilts
        // 0.22 degrees towards the bitangent); FP32 encoding adds ~1e-5 degrees: 1 degree is generous, and a
        // frame error (tilt towards the bitangent or the wrong sign) is 40+ degrees away.
        EXPECT_LT(offNominal, 1.0);
        EXPECT_NEAR(tilt, 30.0, 1.0);
        EXPECT_GT(glm::dot(got, s.tangent), 0.45);
        // Against the texel's own normal only float arithmetic remains (normalize, encode, decode).
        EXPECT_LT(offExact, 0.02);
    }
}

TEST(DeferredFeatures, TwoSidedNormalMappedBackFaceGetsTheReversedPerturbedNormal) {
    // glTF 2.0 (3.9.2, "doubleSided"): the back face "must have its normals reversed before the lighting
    // equation is evaluated", i.e. the back of a bumpy surface has the front's perturbed normal, negated.
    // The quad faces away from the camera (N = -Z) with tangent +Y and bitangent cross(N, T) = +X; the map
    // tilts by 30 degrees towards +T, so the front's normal is (0, sin a, -cos a) and the back's
    // (0, -sin a, cos a).
    const double a = 30.0 * kPi / 180.0;
    const glm::vec4 texel(static_cast<float>(0.5 + 0.5 * std::sin(a)), 0.5f,
                          static_cast<float>(0.5 + 0.5 * std::cos(a)), 1.0f);
    std::vector<deferred::SceneTexture> tex = {rgba8Texture(4, 4, false, [&](int, int) { return texel; })};
    deferred::SceneMaterial m = pbrMaterial({0.5f, 0.5f, 0.5f}, 0.0f, 0.5f);
    m.normalMap = {0, false, 1.0f};
    m.doubleSided = true;
    const Scene scene = oneQuad(quadGeometry({0, 0, 0}, {0, 2, 0}, {2, 0, 0}), m, tex);
    auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/>"), kSize, kSize, topCamera(), 1, 25.0,
                           {"Normals"});
    ASSERT_TRUE(run);
    const reference::RefImage rt1 = readGBuffer(*run->renderer, 1);
    const glm::dvec3 got = decodedNormal(rt1.at(kSize / 2, kSize / 2));
    const glm::dvec3 want(0.0, -std::sin(a), std::cos(a));
    std::printf("[  error   ] two-sided normal map from behind: normal %.4f %.4f %.4f, %.2f degrees from the "
                "reversed front normal\n",
                got.x, got.y, got.z, degreesBetween(got, want));
    // Within 1 degree as for the front face (8-bit texels put it 0.25 degrees off).
    EXPECT_LT(degreesBetween(got, want), 1.0);
}

// ---- degenerate geometry ----

bool finite(const reference::RefImage& img) {
    return std::all_of(img.pixels.begin(), img.pixels.end(), [](const reference::Rgba& p) {
        return std::all_of(p.begin(), p.end(), [](double v) { return std::isfinite(v); });
    });
}

TEST(DeferredFeatures, DegenerateGeometryLeavesEveryTargetFinite) {
    auto g = std::make_shared<deferred::MeshGeometry>();
    auto vertex = [&](glm::vec3 p, glm::vec3 n, glm::vec4 t) {
        g->positions.insert(g->positions.end(), {p.x, p.y, p.z});
        g->normals.insert(g->normals.end(), {n.x, n.y, n.z});
        g->uv0.insert(g->uv0.end(), {p.x, p.y});
        g->tangents.insert(g->tangents.end(), {t.x, t.y, t.z, t.w});
        g->bounds.extend(p);
    };
    const glm::vec3 up(0, 0, 1);
    const glm::vec4 tx(1, 0, 0, 1);
    // 0-2: a zero-area triangle (three times one point); 3-5: a collinear one.
    for (int k = 0; k < 3; ++k) {
        vertex({0.5f, 0.5f, 0.0f}, up, tx);
    }
    vertex({-2.0f, -2.0f, 0.0f}, up, tx);
    vertex({0.0f, 0.0f, 0.0f}, up, tx);
    vertex({2.0f, 2.0f, 0.0f}, up, tx);
    // 6-8: a proper triangle whose normals have zero length (normalize gives NaN in the shader).
    vertex({-2.5f, 0.5f, 0.0f}, glm::vec3(0.0f), tx);
    vertex({-0.5f, 0.5f, 0.0f}, glm::vec3(0.0f), tx);
    vertex({-1.5f, 2.5f, 0.0f}, glm::vec3(0.0f), tx);
    // 9-11: a proper triangle with zero tangents (the normal map's frame is NaN).
    vertex({0.5f, -2.5f, 0.0f}, up, glm::vec4(0.0f));
    vertex({2.5f, -2.5f, 0.0f}, up, glm::vec4(0.0f));
    vertex({1.5f, -0.5f, 0.0f}, up, glm::vec4(0.0f));
    g->indices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};

    std::vector<deferred::SceneTexture> tex = {
        rgba8Texture(4, 4, false, [](int, int) { return glm::vec4(0.75f, 0.5f, 0.9f, 1.0f); })};
    deferred::SceneMaterial m = pbrMaterial({0.7f, 0.6f, 0.5f}, 0.0f, 0.4f);
    m.normalMap = {0, false, 1.0f};
    m.emissiveColour = {0.5f, 0.4f, 0.3f};
    m.glow = 1.0f; // so Glow and GodRays run too
    deferred::SceneLight point;
    point.type = deferred::LightType::Point;
    point.position = {0.0f, 0.0f, 1.0f};
    point.world = glm::translate(glm::mat4(1.0f), point.position);
    point.intensity = 3.0f;
    deferred::SceneLight spot = point;
    spot.type = deferred::LightType::Spot;
    spot.innerConeAngle = 0.2f;
    spot.outerConeAngle = 0.6f;
    deferred::SceneLight sun;
    sun.type = deferred::LightType::Directional;
    sun.direction = glm::normalize(glm::vec3(0.3f, 0.2f, -1.0f));
    const Scene scene = oneQuad(g, m, tex, {point, spot, sun});
    const std::string passes = "<Pass Type=\"GBuffer\"/><Pass Type=\"HBAO\"/><Pass Type=\"Ambient\"/>"
                               "<Pass Type=\"Glow\"/><Pass Type=\"Lighting\"/><Pass Type=\"GodRays\"/>"
                               "<Pass Type=\"DepthFog\"/><Pass Type=\"EdgeAA\"/><Pass Type=\"DOF\"/>"
                               "<Pass Type=\"EndHDR\"/>";
    for (const char* precision : {"FP16", "FP32"}) {
        SCOPED_TRACE(precision);
        auto run = renderScene(scene, srText(passes, precision), kSize, kSize, topCamera(), 2, 25.0,
                               {"Albedo", "Normals", "SpecularColor", "SelfIllumination"});
        ASSERT_TRUE(run);
        EXPECT_TRUE(finite(run->image)) << "final image";
        for (int rt = 0; rt < 4; ++rt) {
            EXPECT_TRUE(finite(readGBuffer(*run->renderer, rt))) << "RT" << rt;
        }
        const reference::RefImage rt1 = readGBuffer(*run->renderer, 1);
        // Inside the zero-normal triangle (around (-1.5, 1.2)) and the zero-tangent one (around
        // (1.5, -1.8)) the GBuffer's NaN guard leaves the fallback (0, 0, 1), which is also the true normal.
        for (const glm::dvec2 at : {glm::dvec2(-1.5, 1.2), glm::dvec2(1.5, -1.8)}) {
            const reference::Rgba& p = rt1.at(pixelAt(at.x), pixelAt(at.y));
            ASSERT_GT(p[2], 0.0) << "no surface at " << at.x << "," << at.y;
            // FP16 stores 0.5 exactly, so the decoded fallback is exactly (0, 0, 1) in both precisions.
            EXPECT_GT(decodedNormal(p).z, 1.0 - 1e-6) << at.x << "," << at.y;
        }
    }
}

} // namespace
} // namespace ppfx::test
