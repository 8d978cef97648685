// The project's own test scenes (deferred/testscenes): every registered scene is written in both glTF forms,
// loaded by the deferred core's loader without a single diagnostic, and holds exactly what its writer
// reported; the numbers renderer checks rely on (light positions, Blinn-Phong values, depths, quarters) are
// checked against the loaded scene; the shapes' frames follow glTF; bad input and unwritable paths fail
// cleanly.
#include "testscenes/TestScenes.h"

#include "TestSupport.h"
#include "scene/PbrMapping.h"
#include "scene/SceneLoader.h"
#include "testscenes/GltfWriter.h"
#include "testscenes/Shapes.h"
#include "testscenes/TextureImages.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <set>

namespace ppfx::deferred::testscenes {
namespace {

namespace fs = std::filesystem;

#define EXPECT_VEC3_NEAR(a, b, tol)                                                                          \
    do {                                                                                                     \
        const glm::vec3 va_ = (a), vb_ = (b);                                                                \
        EXPECT_NEAR(va_.x, vb_.x, tol);                                                                      \
        EXPECT_NEAR(va_.y, vb_.y, tol);                                                                      \
        EXPECT_NEAR(va_.z, vb_.z, tol);                                                                      \
    } while (0)

std::optional<Scene> loadClean(const fs::path& file) {
    Diagnostics diags;
    std::optional<Scene> scene = loadScene(file.string(), diags);
    EXPECT_TRUE(scene.has_value()) << file << "\n" << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty()) << file << "\n" << formatDiagnostics(diags);
    return scene;
}

glm::vec3 vec3At(const std::vector<float>& v, std::size_t i) {
    return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

// Which textures the materials sample as colour (sRGB) and which as data, as the loader marks them.
void textureUses(const std::vector<MaterialDesc>& materials, std::size_t count, std::vector<char>& colour,
                 std::vector<char>& data) {
    colour.assign(count, 0);
    data.assign(count, 0);
    for (const MaterialDesc& m : materials) {
        for (int t : {m.baseColourTexture, m.emissiveTexture, m.lightMap, m.reflectionMap}) {
            if (t >= 0) {
                colour[t] = 1;
            }
        }
        for (int t :
             {m.metallicRoughnessTexture, m.normalTexture, m.occlusionTexture, m.heightMap, m.glowMap}) {
            if (t >= 0) {
                data[t] = 1;
            }
        }
    }
}

std::uint64_t decodedHash(const image::Image& img) {
    Rgba8Image px;
    px.width = img.width;
    px.height = img.height;
    px.pixels.resize(img.byteSize());
    std::memcpy(px.pixels.data(), img.pixels.data(), img.byteSize());
    return px.hash();
}

void expectMaterial(const SceneMaterial& got, const MaterialDesc& want) {
    SCOPED_TRACE("material " + want.name);
    if (!want.name.empty()) {
        EXPECT_EQ(got.name, want.name);
    }
    EXPECT_FLOAT_EQ(got.baseColour.r, want.baseColour.r);
    EXPECT_FLOAT_EQ(got.baseColour.g, want.baseColour.g);
    EXPECT_FLOAT_EQ(got.baseColour.b, want.baseColour.b);
    EXPECT_FLOAT_EQ(got.opacity, want.baseColour.a);
    EXPECT_FLOAT_EQ(got.metallic, want.metallic);
    EXPECT_FLOAT_EQ(got.roughness, want.roughness);
    EXPECT_VEC3_NEAR(got.diffuseColour, glm::vec3(want.baseColour) * (1.0f - want.metallic), 1e-6f);
    EXPECT_VEC3_NEAR(got.emissiveColour, want.emissiveColour(), 1e-5f);
    EXPECT_EQ(got.alphaMode, want.alphaMode);
    EXPECT_FLOAT_EQ(got.alphaCutoff, want.alphaCutoff);
    EXPECT_EQ(got.doubleSided, want.doubleSided);
    EXPECT_EQ(got.diffuseMap.texture, want.baseColourTexture);
    EXPECT_EQ(got.metallicRoughnessMap.texture, want.metallicRoughnessTexture);
    EXPECT_EQ(got.normalMap.texture, want.normalTexture);
    if (want.normalTexture >= 0) {
        EXPECT_FLOAT_EQ(got.normalMap.scale, want.normalScale);
    }
    EXPECT_EQ(got.emissiveMap.texture, want.emissiveTexture);
    EXPECT_EQ(got.occlusionMap.texture, want.occlusionTexture);
    EXPECT_EQ(got.heightMap.texture, want.heightMap);
    EXPECT_EQ(got.glowMap.texture, want.glowMap);
    EXPECT_EQ(got.lightMap.texture, want.lightMap);
    EXPECT_EQ(got.reflectionMap.texture, want.reflectionMap);
    // Unset extras leave the loader's defaults, which a fresh SceneMaterial holds.
    const SceneMaterial defaults;
    EXPECT_FLOAT_EQ(got.glow, want.glow.value_or(defaults.glow));
    EXPECT_FLOAT_EQ(got.parallaxScale, want.parallaxScale.value_or(defaults.parallaxScale));
    EXPECT_FLOAT_EQ(got.indexOfRefraction, want.indexOfRefraction.value_or(defaults.indexOfRefraction));
    EXPECT_FLOAT_EQ(got.fresnelReflectionPower,
                    want.fresnelReflectionPower.value_or(defaults.fresnelReflectionPower));
}

void expectContents(const Scene& scene, const SceneContents& c) {
    ASSERT_EQ(scene.instances().size(), c.instanceCount());
    for (std::size_t i = 0; i < c.instanceCount(); ++i) {
        const MeshInstance& inst = scene.instances()[i];
        const MeshInfo& mesh = c.meshes[c.instanceMeshes[i]];
        SCOPED_TRACE("instance " + inst.name);
        EXPECT_EQ(inst.mesh, c.instanceMeshes[i]);
        EXPECT_EQ(inst.material, mesh.material);
        EXPECT_EQ(inst.geometry->vertexCount(), mesh.vertexCount);
        EXPECT_EQ(inst.geometry->triangleCount(), mesh.triangleCount);
        EXPECT_EQ(inst.geometry->tangents.empty(), !mesh.hasTangents);
        EXPECT_EQ(inst.geometry->uv0.empty(), !mesh.hasUv0);
    }

    ASSERT_EQ(scene.materials().size(), c.materials.size()); // no primitive fell back on the default
    for (std::size_t i = 0; i < c.materials.size(); ++i) {
        expectMaterial(scene.materials()[i], c.materials[i]);
    }

    ASSERT_EQ(scene.textures().size(), c.textures.size());
    std::vector<char> colour;
    std::vector<char> data;
    textureUses(c.materials, c.textures.size(), colour, data);
    for (std::size_t i = 0; i < c.textures.size(); ++i) {
        const SceneTexture& t = scene.textures()[i];
        SCOPED_TRACE("texture " + c.textures[i].name);
        EXPECT_EQ(t.name, c.textures[i].name);
        EXPECT_EQ(t.image.width, c.textures[i].width);
        EXPECT_EQ(t.image.height, c.textures[i].height);
        ASSERT_EQ(t.image.channels, 4);
        ASSERT_EQ(t.image.type, image::PixelType::U8);
        EXPECT_EQ(decodedHash(t.image), c.textures[i].pixelHash) << "the decoded pixels differ";
        EXPECT_EQ(t.usedAsColour, colour[i] != 0);
        EXPECT_EQ(t.usedAsData, data[i] != 0);
    }

    ASSERT_EQ(scene.lights().size(), c.lights.size());
    for (std::size_t i = 0; i < c.lights.size(); ++i) {
        const SceneLight& got = scene.lights()[i];
        const PlacedLight& want = c.lights[i];
        SCOPED_TRACE("light " + want.light.name);
        EXPECT_EQ(got.name, want.light.name);
        EXPECT_EQ(got.type, want.light.type);
        EXPECT_VEC3_NEAR(got.colour, want.light.colour, 1e-6f);
        EXPECT_FLOAT_EQ(got.intensity, want.light.intensity);
        EXPECT_FLOAT_EQ(got.range, want.light.range);
        if (want.light.type == LightType::Spot) {
            EXPECT_FLOAT_EQ(got.innerConeAngle, want.light.innerConeAngle);
            EXPECT_FLOAT_EQ(got.outerConeAngle, want.light.outerConeAngle);
        }
        EXPECT_VEC3_NEAR(got.position, want.position, 1e-5f);
        EXPECT_VEC3_NEAR(got.direction, want.direction, 1e-5f);
    }

    ASSERT_EQ(scene.cameras().size(), c.cameras.size());
    for (std::size_t i = 0; i < c.cameras.size(); ++i) {
        const SceneCamera& got = scene.cameras()[i];
        const PlacedCamera& want = c.cameras[i];
        SCOPED_TRACE("camera " + want.camera.name);
        EXPECT_EQ(got.name, want.camera.name);
        EXPECT_EQ(got.type, want.camera.type);
        if (want.camera.type == ProjectionType::Perspective) {
            EXPECT_FLOAT_EQ(got.yfov, want.camera.yfov);
            EXPECT_FLOAT_EQ(got.aspect, want.camera.aspect);
        } else {
            EXPECT_FLOAT_EQ(got.xmag, want.camera.xmag);
            EXPECT_FLOAT_EQ(got.ymag, want.camera.ymag);
        }
        EXPECT_FLOAT_EQ(got.znear, want.camera.znear);
        EXPECT_FLOAT_EQ(got.zfar, want.camera.zfar);
        EXPECT_VEC3_NEAR(got.position(), want.position, 1e-5f);
        EXPECT_VEC3_NEAR(glm::mat3(got.world) * glm::vec3(0, 0, -1), want.forward, 1e-5f);
        EXPECT_VEC3_NEAR(glm::mat3(got.world) * glm::vec3(0, 1, 0), want.up, 1e-5f);
    }

    EXPECT_VEC3_NEAR(scene.bounds().min, c.bounds.min, 1e-4f);
    EXPECT_VEC3_NEAR(scene.bounds().max, c.bounds.max, 1e-4f);
}

// ---- every registered scene ----

class TestScenesAll : public ::testing::TestWithParam<std::string> {};

TEST_P(TestScenesAll, LoadsCleanlyAndHoldsWhatWasWritten) {
    const std::optional<TestScene> entry = findTestScene(GetParam());
    ASSERT_TRUE(entry);
    const fs::path dir = test::scratchDir("testscenes-" + GetParam());
    std::ptrdiff_t written = 0;
    for (const char* ext : {".gltf", ".glb"}) {
        const fs::path file = dir / (GetParam() + ext);
        std::string error;
        const std::optional<SceneContents> contents = entry->write(file, error);
        ASSERT_TRUE(contents) << error;
        ASSERT_TRUE(fs::exists(file));
        const std::optional<Scene> scene = loadClean(file);
        ASSERT_TRUE(scene);
        SCOPED_TRACE(file.string());
        expectContents(*scene, *contents);
        EXPECT_EQ(scene->cameras().size(), 1u) << "every test scene brings its own camera";
        // Nothing beside the file: buffers and images are embedded in both forms.
        EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), ++written);
    }
}

std::vector<std::string> sceneNames() {
    std::vector<std::string> names;
    for (const TestScene& s : testScenes()) {
        names.push_back(s.name);
    }
    return names;
}

INSTANTIATE_TEST_SUITE_P(TestScenes, TestScenesAll, ::testing::ValuesIn(sceneNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = info.param;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(TestScenes, RegistryListsEverySceneOnceWithADescription) {
    const std::vector<std::string> expected{
        "plane-point-light", "ao-open-plane", "ao-inner-corner", "fog-depths", "no-lights",
        "emissive-glow",     "room",          "bench-30"};
    EXPECT_EQ(sceneNames(), expected);
    for (const TestScene& s : testScenes()) {
        EXPECT_FALSE(s.description.empty()) << s.name;
        EXPECT_TRUE(s.write) << s.name;
    }
    EXPECT_FALSE(findTestScene("no-such-scene"));
}

// ---- the numbers renderer checks use ----

TEST(TestScenes, PlanePointLightAsTheLoaderMapsIt) {
    const fs::path file = test::scratchDir("testscenes-plane") / "plane.gltf";
    std::string error;
    const std::optional<PlanePointLight> s = writePlanePointLight(file, error);
    ASSERT_TRUE(s) << error;
    const std::optional<Scene> scene = loadClean(file);
    ASSERT_TRUE(scene);

    ASSERT_EQ(scene->lights().size(), 1u);
    const SceneLight& light = scene->lights()[0];
    EXPECT_EQ(light.type, LightType::Point);
    EXPECT_VEC3_NEAR(light.position, s->lightPosition, 1e-6f);
    EXPECT_VEC3_NEAR(light.colour, s->light.colour, 1e-6f);
    EXPECT_FLOAT_EQ(light.intensity, s->light.intensity);
    EXPECT_FLOAT_EQ(light.range, s->light.range);
    EXPECT_GT(s->lightPosition.z, s->planeZ);
    EXPECT_GT(s->light.range, s->lightPosition.z - s->planeZ) << "the light must reach the plane";

    // The Blinn-Phong inputs, by the formulas of scene/PbrMapping.h worked out here, not called.
    ASSERT_EQ(scene->materials().size(), 1u);
    const SceneMaterial& m = scene->materials()[0];
    const float r = s->material.roughness;
    EXPECT_FLOAT_EQ(s->material.metallic, 0.0f);
    EXPECT_VEC3_NEAR(s->diffuseColour, glm::vec3(s->material.baseColour), 1e-6f);
    EXPECT_VEC3_NEAR(s->specularColour, glm::vec3(0.04f), 1e-6f);
    EXPECT_NEAR(s->specularExponent, std::clamp(2.0f / (r * r * r * r) - 2.0f, 1.0f, 2048.0f), 1e-3f);
    EXPECT_VEC3_NEAR(m.diffuseColour, s->diffuseColour, 1e-6f);
    EXPECT_VEC3_NEAR(m.specularColour, s->specularColour, 1e-6f);
    EXPECT_FLOAT_EQ(m.specularExponent, s->specularExponent);

    // The plane: one square in the XY plane, normal +Z.
    ASSERT_EQ(scene->instances().size(), 1u);
    const MeshGeometry& g = *scene->instances()[0].geometry;
    for (std::size_t i = 0; i < g.vertexCount(); ++i) {
        EXPECT_VEC3_NEAR(vec3At(g.normals, i), glm::vec3(0, 0, 1), 0.0f);
    }
    EXPECT_VEC3_NEAR(scene->bounds().min, glm::vec3(-s->planeSize / 2, -s->planeSize / 2, s->planeZ), 1e-6f);
    EXPECT_VEC3_NEAR(scene->bounds().max, glm::vec3(s->planeSize / 2, s->planeSize / 2, s->planeZ), 1e-6f);

    // The orthographic camera looks straight down and sees nothing but the plane.
    ASSERT_EQ(scene->cameras().size(), 1u);
    const SceneCamera& cam = scene->cameras()[0];
    EXPECT_EQ(cam.type, ProjectionType::Orthographic);
    EXPECT_FLOAT_EQ(cam.xmag, s->camera.xmag);
    EXPECT_FLOAT_EQ(cam.ymag, s->camera.ymag);
    EXPECT_FLOAT_EQ(cam.xmag, cam.ymag);
    EXPECT_VEC3_NEAR(cam.position(), s->cameraPosition, 1e-6f);
    EXPECT_VEC3_NEAR(glm::mat3(cam.world) * glm::vec3(0, 0, -1), glm::vec3(0, 0, -1), 1e-6f);
    EXPECT_VEC3_NEAR(glm::mat3(cam.world) * glm::vec3(0, 1, 0), glm::vec3(0, 1, 0), 1e-6f);
    EXPECT_LT(cam.xmag, s->planeSize / 2);
    const float planeDepth = s->cameraPosition.z - s->planeZ;
    EXPECT_GT(planeDepth, cam.znear);
    EXPECT_LT(planeDepth, cam.zfar);
}

TEST(TestScenes, FogQuadsSitAtTheirDepthsAndCoverTheirQuarters) {
    const fs::path file = test::scratchDir("testscenes-fog") / "fog.glb";
    std::string error;
    const std::optional<FogDepths> s = writeFogDepths(file, error);
    ASSERT_TRUE(s) << error;
    const std::optional<Scene> scene = loadClean(file);
    ASSERT_TRUE(scene);
    ASSERT_EQ(scene->cameras().size(), 1u);
    const SceneCamera& cam = scene->cameras()[0];
    EXPECT_EQ(cam.type, ProjectionType::Perspective);
    EXPECT_FLOAT_EQ(cam.zfar, s->zfar);
    EXPECT_FLOAT_EQ(cam.aspect, 0.0f) << "the viewport decides the aspect";
    ASSERT_EQ(scene->instances().size(), 4u);
    std::set<Quarter> quarters;
    for (std::size_t i = 0; i < 4; ++i) {
        const FogQuad& q = s->quads[i];
        SCOPED_TRACE("quad at depth " + std::to_string(q.depth));
        quarters.insert(q.quarter);
        EXPECT_LT(q.depth, s->zfar);
        if (i > 0) {
            EXPECT_GT(q.depth, s->quads[i - 1].depth);
        }
        const MeshInstance& inst = scene->instances()[i];
        const glm::vec3 viewCentre = apply(cam.view(), inst.bounds.centre());
        EXPECT_NEAR(-viewCentre.z, q.depth, 1e-4f);
        EXPECT_NEAR(inst.bounds.size().z, 0.0f, 1e-6f) << "camera-facing";
        for (float aspect : {1.0f, 16.0f / 9.0f, s->maxAspect}) {
            const glm::mat4 clip = cam.projection(aspect) * cam.view();
            const auto ndc = [&](const glm::vec3& p) {
                const glm::vec4 c = clip * glm::vec4(p, 1.0f);
                return glm::vec3(c) / c.w;
            };
            const glm::vec3 a = ndc(inst.bounds.min);
            const glm::vec3 b = ndc(inst.bounds.max);
            const bool left = q.quarter == Quarter::TopLeft || q.quarter == Quarter::BottomLeft;
            const bool top = q.quarter == Quarter::TopLeft || q.quarter == Quarter::TopRight;
            // Inner edges on the centre lines, outer edges past the border (NDC y points up the image).
            EXPECT_NEAR(left ? b.x : a.x, 0.0f, 1e-5f) << "aspect " << aspect;
            EXPECT_NEAR(top ? a.y : b.y, 0.0f, 1e-5f) << "aspect " << aspect;
            EXPECT_GE(left ? -a.x : b.x, 1.0f) << "aspect " << aspect;
            EXPECT_GE(top ? b.y : -a.y, 1.0f) << "aspect " << aspect;
            EXPECT_GT(a.z, -1.0f);
            EXPECT_LT(a.z, 1.0f);
        }
    }
    EXPECT_EQ(quarters.size(), 4u) << "one quad per quarter";
    ASSERT_EQ(scene->lights().size(), 1u);
    EXPECT_EQ(scene->lights()[0].type, LightType::Directional);
    EXPECT_VEC3_NEAR(scene->lights()[0].direction, s->lightDirection, 1e-6f);
}

TEST(TestScenes, AoScenesFrameWhatTheyPromise) {
    const fs::path dir = test::scratchDir("testscenes-ao");
    std::string error;
    const std::optional<AoOpenPlane> open = writeAoOpenPlane(dir / "open.gltf", error);
    ASSERT_TRUE(open) << error;
    const std::optional<Scene> openScene = loadClean(dir / "open.gltf");
    ASSERT_TRUE(openScene);
    // The rays through the corners of the widest view meet the plane inside it.
    const SceneCamera& cam = openScene->cameras()[0];
    const glm::mat4 inv = glm::inverse(cam.projection(open->maxAspect) * cam.view());
    for (float x : {-1.0f, 1.0f}) {
        for (float y : {-1.0f, 1.0f}) {
            const glm::vec4 far = inv * glm::vec4(x, y, 1.0f, 1.0f);
            const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - cam.position());
            ASSERT_LT(dir.y, 0.0f) << "corner " << x << "," << y << " looks above the horizon";
            const glm::vec3 hit = cam.position() + dir * (-cam.position().y / dir.y);
            EXPECT_LT(std::abs(hit.x), open->planeSize / 2) << "corner " << x << "," << y;
            EXPECT_LT(std::abs(hit.z), open->planeSize / 2) << "corner " << x << "," << y;
        }
    }

    const std::optional<AoInnerCorner> corner = writeAoInnerCorner(dir / "corner.gltf", error);
    ASSERT_TRUE(corner) << error;
    const std::optional<Scene> cornerScene = loadClean(dir / "corner.gltf");
    ASSERT_TRUE(cornerScene);
    ASSERT_EQ(cornerScene->instances().size(), 3u);
    const glm::vec3 normals[] = {corner->floorNormal, corner->wallXNormal, corner->wallZNormal};
    for (std::size_t i = 0; i < 3; ++i) {
        const MeshInstance& inst = cornerScene->instances()[i];
        SCOPED_TRACE(inst.name + " starts at the corner and faces its way");
        EXPECT_VEC3_NEAR(vec3At(inst.geometry->normals, 0), normals[i], 1e-6f);
        EXPECT_VEC3_NEAR(inst.bounds.min, corner->corner, 1e-5f);
    }
    const SceneCamera& cc = cornerScene->cameras()[0];
    const glm::vec4 clip = cc.projection(1.0f) * cc.view() * glm::vec4(corner->corner, 1.0f);
    EXPECT_LT(std::abs(clip.x / clip.w), 0.5f);
    EXPECT_LT(std::abs(clip.y / clip.w), 0.5f);
    EXPECT_GT(clip.w, 0.0f) << "the corner is in front of the camera";
    // The camera looks into the corner: towards -X and -Z, down.
    const glm::vec3 look = glm::mat3(cc.world) * glm::vec3(0, 0, -1);
    EXPECT_LT(look.x, 0.0f);
    EXPECT_LT(look.y, 0.0f);
    EXPECT_LT(look.z, 0.0f);
}

TEST(TestScenes, NoLightsAndEmissiveGlowAreWhatTheirNamesSay) {
    const fs::path dir = test::scratchDir("testscenes-lights");
    std::string error;
    const std::optional<NoLights> none = writeNoLights(dir / "none.gltf", error);
    ASSERT_TRUE(none) << error;
    const std::optional<Scene> dark = loadClean(dir / "none.gltf");
    ASSERT_TRUE(dark);
    EXPECT_TRUE(dark->lights().empty());
    EXPECT_EQ(dark->instances().size(), static_cast<std::size_t>(1 + none->boxes + none->spheres)); // + floor
    for (const SceneMaterial& m : dark->materials()) {
        EXPECT_EQ(m.emissiveColour, glm::vec3(0.0f)) << m.name;
        EXPECT_EQ(m.glow, 0.0f) << m.name;
        EXPECT_FALSE(m.glowMap.present()) << m.name;
    }

    const std::optional<EmissiveGlow> glow = writeEmissiveGlow(dir / "glow.gltf", error);
    ASSERT_TRUE(glow) << error;
    const std::optional<Scene> lit = loadClean(dir / "glow.gltf");
    ASSERT_TRUE(lit);
    const SceneMaterial& panel = lit->materials()[glow->panelMaterial];
    EXPECT_FLOAT_EQ(panel.glow, 1.0f);
    EXPECT_FLOAT_EQ(glow->glow, 1.0f);
    EXPECT_VEC3_NEAR(panel.emissiveColour, glow->emissiveColour, 1e-5f);
    EXPECT_GT(glow->emissiveColour.r, 1.0f) << "brighter than any lit surface, so it blooms";
    int glowing = 0;
    for (const SceneMaterial& m : lit->materials()) {
        glowing += m.glow > 0.0f ? 1 : 0;
    }
    EXPECT_EQ(glowing, 1);
    ASSERT_EQ(lit->lights().size(), 1u);
    EXPECT_EQ(lit->lights()[0].type, LightType::Point);
    EXPECT_VEC3_NEAR(lit->lights()[0].position, glow->lightPosition, 1e-6f);
    // The camera sees the panel's front.
    const SceneCamera& cam = lit->cameras()[0];
    EXPECT_GT(glm::dot(cam.position() - glow->panelCentre, glow->panelNormal), 0.0f);
}

TEST(TestScenes, RoomHasEveryMaterialFeature) {
    const fs::path file = test::scratchDir("testscenes-room") / "room.gltf";
    std::string error;
    const std::optional<Room> s = writeRoom(file, error);
    ASSERT_TRUE(s) << error;
    const std::optional<Scene> scene = loadClean(file);
    ASSERT_TRUE(scene);
    const auto& mats = scene->materials();
    const RoomMaterials& m = s->materials;

    EXPECT_GE(s->roomMax.z - s->roomMin.z, 12.0f) << "deep enough for fog and depth of field";
    EXPECT_VEC3_NEAR(scene->bounds().min, s->roomMin, 1e-5f);
    EXPECT_VEC3_NEAR(scene->bounds().max, s->roomMax, 1e-5f);
    const SceneCamera& cam = scene->cameras()[0];
    EXPECT_TRUE(glm::all(glm::greaterThan(cam.position(), s->roomMin)) &&
                glm::all(glm::lessThan(cam.position(), s->roomMax)))
        << "the camera is inside the closed room";

    // Every instance of a room face has normals pointing into the room.
    const glm::vec3 centre = 0.5f * (s->roomMin + s->roomMax);
    for (const MeshInstance& inst : scene->instances()) {
        const int mat = inst.material;
        if (mat == m.floor || mat == m.ceiling || mat == m.backWall || mat == m.leftWall ||
            mat == m.rightWall || mat == m.frontWall) {
            const glm::vec3 p = apply(inst.world, vec3At(inst.geometry->positions, 0));
            const glm::vec3 n = glm::mat3(inst.world) * vec3At(inst.geometry->normals, 0);
            EXPECT_GT(glm::dot(n, centre - p), 0.0f) << inst.name;
        }
    }

    EXPECT_TRUE(mats[m.backWall].normalMap.present());
    EXPECT_FALSE(mats[m.backWall].normalMap.srgb);
    EXPECT_TRUE(mats[m.floor].heightMap.present());
    EXPECT_FLOAT_EQ(mats[m.floor].parallaxScale, *s->contents.materials[m.floor].parallaxScale);
    for (const MeshInstance& inst : scene->instances()) {
        if (inst.material == m.backWall || inst.material == m.floor) {
            EXPECT_FALSE(inst.geometry->tangents.empty()) << inst.name;
        }
    }
    EXPECT_FLOAT_EQ(mats[m.panel].glow, 1.0f);
    EXPECT_GT(mats[m.panel].emissiveColour.r, 1.0f);
    EXPECT_EQ(mats[m.matte].roughness, 1.0f);
    EXPECT_EQ(mats[m.glossy].metallic, 0.0f);
    EXPECT_LT(mats[m.glossy].roughness, 0.5f);
    EXPECT_EQ(mats[m.metal].metallic, 1.0f);
    EXPECT_LT(mats[m.metal].roughness, mats[m.roughMetal].roughness);
    EXPECT_EQ(mats[m.roughMetal].metallic, 1.0f);
    EXPECT_TRUE(mats[m.textured].diffuseMap.present());
    EXPECT_TRUE(mats[m.textured].diffuseMap.srgb);
    EXPECT_GT(mats[m.fresnel].indexOfRefraction, 1.0f);
    EXPECT_TRUE(mats[m.leaf].doubleSided);
    EXPECT_EQ(mats[m.leaf].alphaMode, AlphaMode::Mask);
    int doubleSided = 0;
    for (const SceneMaterial& mat : mats) {
        doubleSided += mat.doubleSided ? 1 : 0;
    }
    EXPECT_EQ(doubleSided, 1) << "only the leaf";

    // The leaf's alpha has both sides of the cutoff; the decoded texture is the generated one.
    const image::Image& leaf = scene->textures()[s->leafTexture].image;
    int opaque = 0;
    int clear = 0;
    for (int y = 0; y < leaf.height; ++y) {
        for (int x = 0; x < leaf.width; ++x) {
            const float a = leaf.sample(x, y, 3);
            EXPECT_EQ(a > mats[m.leaf].alphaCutoff, onLeaf(x, y, leaf.width, leaf.height)) << x << "," << y;
            (a > 0.5f ? opaque : clear) += 1;
        }
    }
    EXPECT_GT(opaque, leaf.width * leaf.height / 4);
    EXPECT_GT(clear, leaf.width * leaf.height / 4);

    ASSERT_EQ(scene->lights().size(), 2u);
    EXPECT_EQ(scene->lights()[s->pointLight].type, LightType::Point);
    EXPECT_EQ(scene->lights()[s->spotLight].type, LightType::Spot);
    for (const SceneLight& l : scene->lights()) {
        EXPECT_TRUE(glm::all(glm::greaterThan(l.position, s->roomMin)) &&
                    glm::all(glm::lessThan(l.position, s->roomMax)))
            << l.name << " is inside the room";
    }
}

TEST(TestScenes, BenchHasAboutThirtyMeshesAndFourLights) {
    const fs::path file = test::scratchDir("testscenes-bench") / "bench.glb";
    std::string error;
    const std::optional<Bench30> s = writeBench30(file, error);
    ASSERT_TRUE(s) << error;
    const std::optional<Scene> scene = loadClean(file);
    ASSERT_TRUE(scene);
    EXPECT_EQ(scene->instances().size(), static_cast<std::size_t>(1 + s->spheres + s->boxes));
    EXPECT_GE(scene->instances().size(), 28u);
    EXPECT_LE(scene->instances().size(), 32u);
    ASSERT_EQ(scene->lights().size(), 4u);
    int spots = 0;
    for (const SceneLight& l : scene->lights()) {
        EXPECT_NE(l.type, LightType::Directional);
        spots += l.type == LightType::Spot ? 1 : 0;
    }
    EXPECT_EQ(spots, 2);
    EXPECT_FLOAT_EQ(scene->materials()[s->glowMaterial].glow, 1.0f);
    EXPECT_FLOAT_EQ(scene->cameras()[0].aspect, static_cast<float>(s->width) / static_cast<float>(s->height));
}

// ---- shapes and textures ----

// Unit normals, unit tangents orthogonal to them, w = +1 with the bitangent cross(n, t) * w pointing up the
// image (towards smaller v), and every triangle wound counter-clockwise around its vertices' normals.
void expectGltfFrames(const MeshData& m, const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    ASSERT_EQ(m.uv0.size(), 2 * m.vertexCount());
    ASSERT_EQ(m.tangents.size(), 4 * m.vertexCount());
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        const glm::vec3 n = vec3At(m.normals, i);
        const glm::vec3 t(m.tangents[4 * i], m.tangents[4 * i + 1], m.tangents[4 * i + 2]);
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(n, t), 0.0f, 1e-5f);
        EXPECT_EQ(m.tangents[4 * i + 3], 1.0f);
    }
    for (std::size_t k = 0; k < m.indices.size(); k += 3) {
        const std::uint32_t i0 = m.indices[k];
        const std::uint32_t i1 = m.indices[k + 1];
        const std::uint32_t i2 = m.indices[k + 2];
        const glm::vec3 e1 = vec3At(m.positions, i1) - vec3At(m.positions, i0);
        const glm::vec3 e2 = vec3At(m.positions, i2) - vec3At(m.positions, i0);
        const glm::vec3 face = glm::cross(e1, e2);
        ASSERT_GT(glm::length(face), 0.0f) << "degenerate triangle " << k / 3;
        const glm::vec3 n = vec3At(m.normals, i0) + vec3At(m.normals, i1) + vec3At(m.normals, i2);
        EXPECT_GT(glm::dot(face, n), 0.0f) << "triangle " << k / 3 << " is wound clockwise";
        // dP/dv from the triangle's UVs; the bitangent must point against it.
        const glm::vec2 d1(m.uv0[2 * i1] - m.uv0[2 * i0], m.uv0[2 * i1 + 1] - m.uv0[2 * i0 + 1]);
        const glm::vec2 d2(m.uv0[2 * i2] - m.uv0[2 * i0], m.uv0[2 * i2 + 1] - m.uv0[2 * i0 + 1]);
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) > 1e-12f) {
            const glm::vec3 dpdv = (e2 * d1.x - e1 * d2.x) / det;
            const glm::vec3 t(m.tangents[4 * i0], m.tangents[4 * i0 + 1], m.tangents[4 * i0 + 2]);
            const glm::vec3 b = glm::cross(vec3At(m.normals, i0), t) * m.tangents[4 * i0 + 3];
            EXPECT_LT(glm::dot(b, dpdv), 0.0f) << "triangle " << k / 3 << ": bitangent points down the image";
        }
    }
}

TEST(TestScenesShapes, FramesFollowGltf) {
    expectGltfFrames(makeQuad({2.0f, 1.0f}, 3), "quad");
    expectGltfFrames(makeFloor({4.0f, 4.0f}, 2), "floor");
    expectGltfFrames(makeBox({1.0f, 2.0f, 3.0f}, Facing::Outward, 2), "box");
    expectGltfFrames(makeBox({1.0f, 2.0f, 3.0f}, Facing::Inward, 2), "room");
    expectGltfFrames(makeUvSphere(1.5f, 12, 24), "sphere");
}

TEST(TestScenesShapes, SizesAndFacings) {
    const MeshData quad = makeQuad({2.0f, 1.0f}, 4);
    EXPECT_EQ(quad.vertexCount(), 25u);
    EXPECT_EQ(quad.triangleCount(), 32u);
    EXPECT_VEC3_NEAR(vec3At(quad.normals, 0), glm::vec3(0, 0, 1), 0.0f);
    EXPECT_VEC3_NEAR(vec3At(makeFloor({1.0f, 1.0f}).normals, 0), glm::vec3(0, 1, 0), 1e-6f);

    const MeshData box = makeBox(glm::vec3(2.0f));
    EXPECT_EQ(box.vertexCount(), 24u);
    EXPECT_EQ(box.triangleCount(), 12u);
    for (Facing facing : {Facing::Outward, Facing::Inward}) {
        const MeshData b = makeBox({2.0f, 4.0f, 6.0f}, facing, 3);
        for (std::size_t i = 0; i < b.vertexCount(); ++i) {
            const glm::vec3 p = vec3At(b.positions, i);
            EXPECT_VEC3_NEAR(glm::abs(p), glm::min(glm::abs(p), glm::vec3(1.0f, 2.0f, 3.0f)), 1e-6f);
            const float out = glm::dot(vec3At(b.normals, i), p);
            EXPECT_TRUE(facing == Facing::Outward ? out > 0.0f : out < 0.0f) << i;
        }
    }

    const MeshData sphere = makeUvSphere(2.0f, 8, 16);
    EXPECT_EQ(sphere.vertexCount(), 9u * 17u);
    EXPECT_EQ(sphere.triangleCount(), 2u * 8u * 16u - 2u * 16u); // one triangle per pole cell has no area
    for (std::size_t i = 0; i < sphere.vertexCount(); ++i) {
        const glm::vec3 p = vec3At(sphere.positions, i);
        EXPECT_NEAR(glm::length(p), 2.0f, 1e-5f);
        EXPECT_VEC3_NEAR(vec3At(sphere.normals, i), p / 2.0f, 1e-5f);
    }
}

TEST(TestScenesShapes, BrickNormalMapTiltsUpOnTheTopBevel) {
    // One brick row of 16 texels: mortar rows 0-1 and 14-15, bevels 2 texels wide.
    const HeightField h = brickHeights(32, 16, 1, 1, 4, 2, false);
    EXPECT_EQ(h.at(16, 0), 0.0f);
    EXPECT_EQ(h.at(16, 8), 1.0f);
    const Rgba8Image n = normalMapImage(h, 4.0f);
    EXPECT_GT(n.at(16, 3).g, 128) << "the top bevel faces up the image (+Y of the tangent frame)";
    EXPECT_LT(n.at(16, 12).g, 128) << "the bottom bevel faces down";
    EXPECT_LT(n.at(3, 8).r, 128) << "the left bevel faces left (-X)";
    EXPECT_EQ(n.at(16, 8), glm::u8vec4(128, 128, 255, 255)) << "the flat face points straight out";
}

TEST(TestScenesShapes, TransformsTurnMinusZTowardsTheTarget) {
    const Transform t = Transform::lookAt({1.0f, 2.0f, 3.0f}, {4.0f, 0.0f, -3.0f});
    EXPECT_VEC3_NEAR(t.forward(), glm::normalize(glm::vec3(3.0f, -2.0f, -6.0f)), 1e-6f);
    EXPECT_NEAR(glm::dot(t.forward(), t.up()), 0.0f, 1e-6f);
    EXPECT_GT(t.up().y, 0.0f) << "a camera aimed sideways keeps +Y up";
    EXPECT_VEC3_NEAR(apply(t.matrix(), glm::vec3(0.0f)), glm::vec3(1.0f, 2.0f, 3.0f), 1e-6f);
    // Straight down, where "up" gives no right vector: still a rotation, still aimed.
    const Transform down = Transform::aimed(glm::vec3(0.0f), {0.0f, -1.0f, 0.0f});
    EXPECT_VEC3_NEAR(down.forward(), glm::vec3(0, -1, 0), 1e-6f);
    EXPECT_NEAR(glm::determinant(glm::mat3_cast(down.rotation)), 1.0f, 1e-6f);
    EXPECT_VEC3_NEAR(Transform::lookAt({0, 0, 5}, glm::vec3(0.0f)).forward(), glm::vec3(0, 0, -1), 1e-6f);
}

// ---- the writer's failures ----

TEST(TestScenesWriter, UnwritablePathsFailWithAMessageAndLeaveNothing) {
    const fs::path dir = test::scratchDir("testscenes-unwritable");
    test::writeFile(dir / "file.txt", "not a folder");
    std::string error;
    for (const fs::path& bad : {dir / "file.txt" / "scene.gltf", dir / "missing" / "scene.gltf"}) {
        error.clear();
        EXPECT_FALSE(writePlanePointLight(bad, error)) << bad;
        EXPECT_NE(error.find(bad.string()), std::string::npos) << error;
    }
    error.clear();
    EXPECT_FALSE(writeRoom(dir / "room.obj", error));
    EXPECT_NE(error.find(".gltf or .glb"), std::string::npos) << error;
    fs::create_directories(dir / "scene.gltf"); // a folder where the file should go
    error.clear();
    EXPECT_FALSE(writeFogDepths(dir / "scene.gltf", error));
    EXPECT_FALSE(error.empty());
    // Only what the test made: no temporary files, no partial scenes.
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir)) {
        left.push_back(e.path().filename().string());
    }
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{"file.txt", "scene.gltf"}));
}

TEST(TestScenesWriter, BadInputIsRefusedBeforeAnythingIsWritten) {
    GltfWriter w;
    MeshData broken = makeQuad({1.0f, 1.0f});
    broken.normals.pop_back();
    EXPECT_EQ(w.addMesh(broken, -1, "broken"), -1);
    MeshData pastEnd = makeQuad({1.0f, 1.0f});
    pastEnd.indices[2] = 99;
    EXPECT_EQ(w.addMesh(pastEnd, -1, "past the end"), -1);
    MaterialDesc m;
    m.normalTexture = 3;
    EXPECT_EQ(w.addMaterial(m), -1);
    EXPECT_EQ(w.addTexture(Rgba8Image{2, 2, {1, 2, 3}}), -1);
    CameraDesc cam;
    cam.znear = 0.0f;
    EXPECT_EQ(w.addCamera(cam, {}), -1);
    LightDesc spot;
    spot.type = LightType::Spot;
    spot.innerConeAngle = 0.9f;
    spot.outerConeAngle = 0.5f;
    EXPECT_EQ(w.addLight(spot, {}), -1);
    EXPECT_EQ(w.addMeshNode(0), -1);
    EXPECT_EQ(w.problems().size(), 7u);

    const fs::path file = test::scratchDir("testscenes-bad") / "bad.gltf";
    std::string error;
    EXPECT_FALSE(w.write(file, error));
    EXPECT_NE(error.find("mesh 'broken'"), std::string::npos) << error;
    EXPECT_NE(error.find("index 99"), std::string::npos) << error;
    EXPECT_NE(error.find("normalTexture"), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(file));
}

TEST(TestScenesWriter, SharedMeshesStoreTheirGeometryOnce) {
    GltfWriter w;
    const int a = w.addMaterial(MaterialDesc{});
    const int b = w.addMaterial(MaterialDesc{});
    const int sphere = w.addMesh(makeUvSphere(1.0f, 8, 16), a, "a");
    const std::size_t bytes = w.model().buffers[0].data.size();
    const int other = w.addMeshSharing(sphere, b, "b");
    EXPECT_EQ(w.model().buffers[0].data.size(), bytes);
    w.addMeshNode(sphere);
    w.addMeshNode(other, Transform::at({3.0f, 0.0f, 0.0f}));
    const fs::path file = test::scratchDir("testscenes-shared") / "shared.gltf";
    std::string error;
    ASSERT_TRUE(w.write(file, error)) << error;
    const std::optional<Scene> scene = loadClean(file);
    ASSERT_TRUE(scene);
    expectContents(*scene, w.contents());
    EXPECT_EQ(scene->instances()[1].material, b);
    EXPECT_NEAR(scene->bounds().max.x, 4.0f, 1e-6f);
}

} // namespace
} // namespace ppfx::deferred::testscenes
