// The Scene's own math without any file: the PBR -> Blinn-Phong mapping numbers, boxes, the default camera.
#include "scene/Scene.h"

#include "scene/PbrMapping.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace ppfx::deferred {
namespace {

TEST(ScenePbrMapping, DielectricKeepsBaseColourAsDiffuseAndFourPercentSpecular) {
    const glm::vec3 base(0.8f, 0.2f, 0.1f);
    const glm::vec3 d = diffuseFromPbr(base, 0.0f);
    const glm::vec3 s = specularFromPbr(base, 0.0f);
    EXPECT_FLOAT_EQ(d.r, 0.8f);
    EXPECT_FLOAT_EQ(d.g, 0.2f);
    EXPECT_FLOAT_EQ(d.b, 0.1f);
    EXPECT_FLOAT_EQ(s.r, 0.04f);
    EXPECT_FLOAT_EQ(s.g, 0.04f);
    EXPECT_FLOAT_EQ(s.b, 0.04f);
}

TEST(ScenePbrMapping, MetalHasNoDiffuseAndBaseColouredSpecular) {
    const glm::vec3 base(0.9f, 0.6f, 0.3f);
    EXPECT_FLOAT_EQ(diffuseFromPbr(base, 1.0f).r, 0.0f);
    EXPECT_FLOAT_EQ(specularFromPbr(base, 1.0f).g, 0.6f);
    // Half metallic: halfway in both.
    EXPECT_FLOAT_EQ(diffuseFromPbr(base, 0.5f).r, 0.45f);
    EXPECT_FLOAT_EQ(specularFromPbr(base, 0.5f).r, 0.5f * (0.04f + 0.9f));
}

TEST(ScenePbrMapping, ExponentIsTwoOverRoughnessToTheFourthMinusTwoClamped) {
    EXPECT_FLOAT_EQ(specularExponentFromRoughness(0.5f), 30.0f); // 2 / 0.0625 - 2
    EXPECT_NEAR(specularExponentFromRoughness(0.25f), 2.0f / 0.00390625f - 2.0f, 1e-3f);
    EXPECT_FLOAT_EQ(specularExponentFromRoughness(1.0f), 1.0f); // 0, clamped up
    EXPECT_FLOAT_EQ(specularExponentFromRoughness(0.0f), 2048.0f);
    EXPECT_FLOAT_EQ(specularExponentFromRoughness(0.1f), 2048.0f); // 19998, clamped down
    EXPECT_FLOAT_EQ(specularExponentFromRoughness(-1.0f), 2048.0f);
    // Rougher is never sharper.
    float previous = 1e9f;
    for (int i = 0; i <= 100; ++i) {
        const float e = specularExponentFromRoughness(i / 100.0f);
        EXPECT_LE(e, previous);
        previous = e;
    }
}

TEST(ScenePbrMapping, OcclusionFollowsGltfStrength) {
    EXPECT_FLOAT_EQ(occlusionFromPbr(0.2f, 1.0f), 0.2f);
    EXPECT_FLOAT_EQ(occlusionFromPbr(0.2f, 0.0f), 1.0f);
    EXPECT_FLOAT_EQ(occlusionFromPbr(0.2f, 0.5f), 0.6f);
}

TEST(SceneAabb, EmptyUntilExtendedAndTransformedByCorners) {
    Aabb box;
    EXPECT_TRUE(box.empty());
    EXPECT_TRUE(box.transformed(glm::mat4(1.0f)).empty());
    box.extend(glm::vec3(-1.0f, 0.0f, 0.0f));
    box.extend(glm::vec3(1.0f, 2.0f, 0.5f));
    EXPECT_FALSE(box.empty());
    const Aabb r = box.transformed(glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1)));
    EXPECT_NEAR(r.min.x, -2.0f, 1e-5f);
    EXPECT_NEAR(r.max.x, 0.0f, 1e-5f);
    EXPECT_NEAR(r.min.y, -1.0f, 1e-5f);
    EXPECT_NEAR(r.max.y, 1.0f, 1e-5f);
}

Scene sceneWithBox(const glm::vec3& lo, const glm::vec3& hi) {
    Scene::Parts parts;
    auto g = std::make_shared<MeshGeometry>();
    g->bounds.extend(lo);
    g->bounds.extend(hi);
    MeshInstance inst;
    inst.geometry = g;
    inst.bounds = g->bounds;
    parts.instances.push_back(inst);
    return Scene(std::move(parts));
}

// Every corner of the box lies strictly inside the clip volume of the camera.
::testing::AssertionResult framesBox(const SceneCamera& cam, const Aabb& box, float aspect) {
    const glm::mat4 clip = cam.projection(aspect) * cam.view();
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c{(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                          (i & 4) ? box.max.z : box.min.z};
        const glm::vec4 p = clip * glm::vec4(c, 1.0f);
        if (!(p.w > 0.0f) || std::abs(p.x) >= p.w || std::abs(p.y) >= p.w || std::abs(p.z) >= p.w) {
            return ::testing::AssertionFailure()
                   << "corner " << c.x << "," << c.y << "," << c.z << " -> clip " << p.x << "," << p.y << ","
                   << p.z << "," << p.w;
        }
    }
    return ::testing::AssertionSuccess();
}

TEST(SceneDefaultCamera, ContainsTheBoundsAtEveryAspect) {
    const Scene scene = sceneWithBox(glm::vec3(3.0f, -1.0f, -20.0f), glm::vec3(9.0f, 4.0f, -2.0f));
    for (float aspect : {0.25f, 0.5f, 1.0f, 16.0f / 9.0f, 4.0f}) {
        const SceneCamera cam = scene.defaultCamera(aspect);
        EXPECT_TRUE(framesBox(cam, scene.bounds(), aspect)) << "aspect " << aspect;
        // Outside the box, on the default direction from its centre, looking at the centre with +Y up.
        const glm::vec3 centre(6.0f, 1.5f, -11.0f);
        const glm::vec3 toCamera = cam.position() - centre;
        EXPECT_NEAR(glm::length(glm::normalize(toCamera) - kDefaultViewDirection), 0.0f, 1e-5f);
        EXPECT_GT(glm::length(toCamera), 0.5f * glm::length(scene.bounds().size()));
        const glm::vec3 forward = glm::mat3(cam.world) * glm::vec3(0, 0, -1);
        EXPECT_NEAR(glm::length(forward + kDefaultViewDirection), 0.0f, 1e-5f);
        const glm::vec3 up = glm::mat3(cam.world) * glm::vec3(0, 1, 0);
        EXPECT_GT(up.y, 0.0f);
        EXPECT_NEAR((glm::mat3(cam.world) * glm::vec3(1, 0, 0)).y, 0.0f, 1e-5f); // no roll
        EXPECT_GT(cam.znear, 0.0f);
        EXPECT_GT(cam.zfar, cam.znear);
    }
}

TEST(SceneDefaultCamera, FlatAndEmptyScenesStillGetFiniteCameras) {
    const Scene flat = sceneWithBox(glm::vec3(-5.0f, 0.0f, -5.0f), glm::vec3(5.0f, 0.0f, 5.0f));
    EXPECT_TRUE(framesBox(flat.defaultCamera(1.0f), flat.bounds(), 1.0f));
    const Scene empty{Scene::Parts{}};
    EXPECT_TRUE(empty.bounds().empty());
    const SceneCamera cam = empty.defaultCamera(1.0f);
    Aabb unit;
    unit.extend(glm::vec3(-0.5f));
    unit.extend(glm::vec3(0.5f));
    EXPECT_TRUE(framesBox(cam, unit, 1.0f));
}

TEST(SceneCamera, OrthographicProjectionUsesMagnifications) {
    SceneCamera cam;
    cam.type = ProjectionType::Orthographic;
    cam.xmag = 2.0f;
    cam.ymag = 1.0f;
    cam.znear = 0.5f;
    cam.zfar = 10.0f;
    const glm::vec4 p = cam.projection(1.0f) * glm::vec4(2.0f, -1.0f, -10.0f, 1.0f);
    EXPECT_NEAR(p.x, 1.0f, 1e-6f);
    EXPECT_NEAR(p.y, -1.0f, 1e-6f);
    EXPECT_NEAR(p.z, 1.0f, 1e-5f);
}

} // namespace
} // namespace ppfx::deferred
