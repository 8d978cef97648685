// The scene's environment: the background shows the lat-long image in the camera's directions, and a
// mirror-like material (huge index of refraction, so the Fresnel reflectance is ~1) reflects it through the
// cube map made from it.
#include "DeferredHarness.h"
#include "GlHarness.h"

#include <cmath>
#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

using deferred::Scene;

// A 64x32 lat-long image whose colour encodes the direction, smoothly across the seam at u = 0 = 1:
// red = 0.5 + 0.5 cos(2 pi u), green = v (texel centres), blue 0.25.
image::Image directionalEnvironment() {
    image::Image env = image::Image::allocate(64, 32, 3, image::PixelType::F32, image::Encoding::Linear);
    for (int y = 0; y < env.height; ++y) {
        for (int x = 0; x < env.width; ++x) {
            env.store(x, y, 0, 0.5f + 0.5f * std::cos(2.0f * 3.14159265f * (x + 0.5f) / env.width));
            env.store(x, y, 1, 1.0f - (y + 0.5f) / env.height); // rows top-down: v = 1 at the top
            env.store(x, y, 2, 0.25f);
        }
    }
    return env;
}

TEST(DeferredEnvironment, TheBackgroundShowsTheEnvironmentWhereThereIsNoSurface) {
    Scene::Parts parts;
    parts.materials.push_back(pbrMaterial({0.5f, 0.5f, 0.5f}, 0.0f, 0.5f));
    parts.instances.push_back(instanceOf(quadGeometry({0, 0, 0}, {0.2f, 0, 0}, {0, 0.2f, 0}), 0));
    parts.environment = directionalEnvironment();
    const Scene scene(std::move(parts));
    auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/>"), 32, 32,
                           orthoCameraDown({0, 0, 5}, 1.0f, 0.1f, 10.0f));
    ASSERT_TRUE(run);
    // The orthographic camera looks down -Z everywhere: the lat-long's centre (u 0.5, v 0.5), bilinear
    // between the four texels around it (red: cos(pi +- pi/64) averaged, 0.0012).
    const reference::Rgba& corner = run->image.at(0, 0);
    EXPECT_NEAR(corner[0], 0.5 - 0.5 * std::cos(3.14159265 / 64.0), 1e-3);
    EXPECT_NEAR(corner[1], 0.5, 1e-3);
    EXPECT_NEAR(corner[2], 0.25, 1e-3);
    EXPECT_EQ(corner[3], 1.0);
    // The quad in the middle is not background: the GBuffer pass leaves the image there untouched (black).
    EXPECT_EQ(run->image.at(16, 16)[0], 0.0);
}

TEST(DeferredEnvironment, AMirrorReflectsTheEnvironmentThroughTheCubeMap) {
    Scene::Parts parts;
    deferred::SceneMaterial mirror = pbrMaterial({0.0f, 0.0f, 0.0f}, 0.0f, 0.5f);
    mirror.indexOfRefraction = 1e6f; // r0 = ((1 - 1/n) / (1 + 1/n))^2, 1 - 4e-6
    parts.materials.push_back(mirror);
    parts.instances.push_back(instanceOf(quadGeometry({0, 0, 0}, {2, 0, 0}, {0, 2, 0}), 0));
    parts.environment = directionalEnvironment();
    const Scene scene(std::move(parts));
    auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/>"), 16, 16,
                           orthoCameraDown({0, 0, 5}, 1.0f, 0.1f, 10.0f), 1, 25.0, {"Albedo"});
    ASSERT_TRUE(run);
    const reference::RefImage albedo = readGBuffer(*run->renderer, 0);
    // Looking down -Z at a +Z normal reflects towards +Z: the lat-long's seam (u = 0 or 1, red 1), equator
    // (v 0.5). The cube map's texels around that direction are a fraction of a lat-long texel away (red
    // within 0.01 of 1).
    const reference::Rgba& p = albedo.at(8, 8);
    EXPECT_NEAR(p[0], 1.0, 0.01);
    EXPECT_NEAR(p[1], 0.5, 0.02);
    EXPECT_NEAR(p[2], 0.25, 0.01);
}

TEST(DeferredEnvironment, ASphereMapReflectsByTheSeedsFormula) {
    // A 3x3 sphere map (extras.ReflectionMap), nearest: its centre texel blue, the rest red. A quad facing
    // the orthographic camera reflects straight back (+Z), which the sphere-map formula puts at the map's
    // centre: m = 2 sqrt(x^2 + y^2 + (z + 1)^2) = 4, uv = (x / m + 1/2, 1 - (y / m + 1/2)) = (1/2, 1/2).
    // Without an index of refraction the reflectivity is 1: the albedo is the reflection.
    Scene::Parts parts;
    deferred::SceneTexture t;
    t.name = "sphere map";
    t.image = image::Image::allocate(3, 3, 4, image::PixelType::U8, image::Encoding::Srgb);
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 3; ++x) {
            const bool centre = x == 1 && y == 1;
            t.image.store(x, y, 0, centre ? 0.0f : 1.0f);
            t.image.store(x, y, 1, 0.0f);
            t.image.store(x, y, 2, centre ? 1.0f : 0.0f);
            t.image.store(x, y, 3, 1.0f);
        }
    }
    t.sampler.minFilter = 0x2600; // GL_NEAREST
    t.sampler.magFilter = 0x2600;
    t.usedAsColour = true;
    parts.textures.push_back(t);
    deferred::SceneMaterial m = pbrMaterial({0.3f, 0.3f, 0.3f}, 0.0f, 0.5f);
    m.reflectionMap = {0, true, 1.0f};
    parts.materials.push_back(m);
    parts.instances.push_back(instanceOf(quadGeometry({0, 0, 0}, {2, 0, 0}, {0, 2, 0}), 0));
    const Scene scene(std::move(parts));
    auto run = renderScene(scene, srText("<Pass Type=\"GBuffer\"/>"), 16, 16,
                           orthoCameraDown({0, 0, 5}, 1.0f, 0.1f, 10.0f), 1, 25.0, {"Albedo"});
    ASSERT_TRUE(run);
    const reference::RefImage albedo = readGBuffer(*run->renderer, 0);
    for (int j = 0; j < 16; ++j) {
        for (int i = 0; i < 16; ++i) {
            ASSERT_EQ(albedo.at(i, j)[0], 0.0) << i << "," << j;
            ASSERT_EQ(albedo.at(i, j)[2], 1.0) << i << "," << j;
        }
    }
}

} // namespace
} // namespace ppfx::test
