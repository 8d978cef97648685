// The plan stage of the deferred core without a GPU: which passes run for which scene (and why not), which
// GBuffer variants materials need, and which targets are allocated with how much memory.
#include "passes/PassRegistry.h"
#include "renderer/Planner.h"

#include <gtest/gtest.h>

namespace ppfx::deferred {
namespace {

std::shared_ptr<MeshGeometry> triangle(bool uv, bool tangents) {
    auto g = std::make_shared<MeshGeometry>();
    g->positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    g->normals = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    if (uv) {
        g->uv0 = {0, 0, 1, 0, 0, 1};
    }
    if (tangents) {
        g->tangents = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
    }
    g->indices = {0, 1, 2};
    for (int i = 0; i < 3; ++i) {
        g->bounds.extend(glm::vec3(g->positions[3 * i], g->positions[3 * i + 1], g->positions[3 * i + 2]));
    }
    return g;
}

Scene sceneOf(std::vector<SceneMaterial> materials, std::vector<SceneLight> lights, bool uv = true,
              bool tangents = true) {
    Scene::Parts parts;
    parts.materials = std::move(materials);
    for (std::size_t i = 0; i < parts.materials.size(); ++i) {
        MeshInstance inst;
        inst.geometry = triangle(uv, tangents);
        inst.bounds = inst.geometry->bounds;
        inst.material = static_cast<int>(i);
        parts.instances.push_back(inst);
    }
    parts.lights = std::move(lights);
    return Scene(std::move(parts));
}

SceneLight pointLight(float intensity = 1.0f, glm::vec3 colour = glm::vec3(1.0f)) {
    SceneLight l;
    l.type = LightType::Point;
    l.intensity = intensity;
    l.colour = colour;
    return l;
}

RenderPlan planOf(const Scene& scene, const RendererDef& def = defaultRenderer(),
                  std::vector<std::string> aovs = {}) {
    RenderRequest r;
    r.width = 320;
    r.height = 180;
    r.aovs = std::move(aovs);
    return planRender(scene, def, r, builtinPasses());
}

bool hasShared(const RenderPlan& p, const std::string& name) {
    for (const TargetSpec& t : p.shared) {
        if (t.name == name) {
            return true;
        }
    }
    return false;
}

TEST(RenderPlan, NoLightsNoLightingNoSpecularTarget) {
    const RenderPlan p = planOf(sceneOf({SceneMaterial{}}, {}));
    ASSERT_NE(p.find("Lighting"), nullptr);
    EXPECT_FALSE(p.runs("Lighting"));
    EXPECT_EQ(p.find("Lighting")->reason, "the scene has no lights");
    EXPECT_FALSE(hasShared(p, "GBuffer.RT2"));
    EXPECT_TRUE(p.runs("GBuffer"));
    EXPECT_TRUE(p.runs("Ambient"));
    EXPECT_TRUE(p.runs("EndHDR"));
}

TEST(RenderPlan, BlackAndZeroIntensityLightsAreLeftOutAndCounted) {
    const RenderPlan p =
        planOf(sceneOf({SceneMaterial{}}, {pointLight(0.0f), pointLight(1.0f, glm::vec3(0.0f))}));
    EXPECT_FALSE(p.runs("Lighting"));
    EXPECT_EQ(p.find("Lighting")->reason, "every light of the scene is black or has intensity 0");
    EXPECT_EQ(p.features.skippedLights, 2);
    const RenderPlan lit = planOf(sceneOf({SceneMaterial{}}, {pointLight(0.0f), pointLight(2.0f)}));
    EXPECT_TRUE(lit.runs("Lighting"));
    EXPECT_TRUE(hasShared(lit, "GBuffer.RT2"));
    EXPECT_EQ(lit.find("Lighting")->variants, std::vector<std::string>{"POINT"});
}

TEST(RenderPlan, NoEmissionNoGlowNoGodRaysNoSelfIlluminationTarget) {
    const RenderPlan p = planOf(sceneOf({SceneMaterial{}}, {pointLight()}));
    EXPECT_FALSE(p.runs("Glow"));
    EXPECT_FALSE(p.runs("GodRays"));
    EXPECT_FALSE(hasShared(p, "GBuffer.RT3"));

    SceneMaterial glowing;
    glowing.emissiveColour = glm::vec3(1.0f, 0.5f, 0.0f);
    glowing.glow = 1.0f;
    const RenderPlan g = planOf(sceneOf({glowing}, {}));
    EXPECT_TRUE(g.runs("Glow"));
    EXPECT_TRUE(g.runs("GodRays"));
    EXPECT_TRUE(hasShared(g, "GBuffer.RT3"));
    EXPECT_GT(g.totalBytes(), p.totalBytes() - 320 * 180 * 8); // RT3 and the glow targets

    // Emission alone does not glow (the original's rule), but it does cast god rays.
    SceneMaterial emissive;
    emissive.emissiveColour = glm::vec3(2.0f);
    const RenderPlan e = planOf(sceneOf({emissive}, {}));
    EXPECT_FALSE(e.runs("Glow"));
    EXPECT_EQ(e.find("Glow")->reason, "no material has a Glow factor above 0");
    EXPECT_TRUE(e.runs("GodRays"));
}

TEST(RenderPlan, BlackAmbientWithoutSelfIlluminationIsLeftOut) {
    const std::string sr = "<SceneRenderer Version=\"1\"><Pass Type=\"GBuffer\"/><Pass Type=\"Ambient\">"
                           "<Float3 Name=\"AmbientColor\">0 0 0</Float3></Pass></SceneRenderer>";
    Diagnostics d;
    const std::optional<RendererDef> def = parseRendererText("t.sr", sr, format::SearchPaths{}, d);
    ASSERT_TRUE(def) << formatDiagnostics(d);
    const RenderPlan p = planOf(sceneOf({SceneMaterial{}}, {}), *def);
    EXPECT_FALSE(p.runs("Ambient"));
    EXPECT_FALSE(hasShared(p, "GBuffer.RT0")) << "nothing reads the albedo";
}

TEST(RenderPlan, VariantsFollowTheMaterialsAndTheMeshes) {
    SceneMaterial plain;
    SceneMaterial mapped;
    mapped.diffuseMap.texture = 0;
    mapped.normalMap.texture = 1;
    mapped.alphaMode = AlphaMode::Mask;
    const RenderPlan p = planOf(sceneOf({plain, mapped, mapped}, {}));
    std::vector<std::string> got = p.find("GBuffer")->variants;
    // Two distinct variants for three instances: equal materials share theirs.
    ASSERT_EQ(got.size(), 2u);
    EXPECT_NE(std::find(got.begin(), got.end(), "SPECULAR"), got.end());
    EXPECT_NE(std::find(got.begin(), got.end(), "DIFFUSE_MAP ALPHA_TEST SPECULAR NORMAL_MAP"), got.end());
    // A normal map on a mesh without tangents (or uv) is left out rather than sampled with garbage.
    const RenderPlan noTangents = planOf(sceneOf({mapped}, {}, true, false));
    EXPECT_EQ(noTangents.find("GBuffer")->variants,
              std::vector<std::string>{"DIFFUSE_MAP ALPHA_TEST SPECULAR"});
}

TEST(RenderPlan, RequestedGBufferViewsKeepTheirTargets) {
    const RenderPlan p = planOf(sceneOf({SceneMaterial{}}, {}), defaultRenderer(), {"SpecularColor", "Glow"});
    EXPECT_TRUE(hasShared(p, "GBuffer.RT2"));
    EXPECT_TRUE(hasShared(p, "GBuffer.RT3"));
}

TEST(RenderPlan, MemoryIsTheSumOfTheTargets) {
    const RenderPlan p = planOf(sceneOf({SceneMaterial{}}, {pointLight()}));
    std::size_t sum = 0;
    for (const TargetSpec& t : p.shared) {
        sum += t.bytes;
    }
    for (const PassPlan& pp : p.passes) {
        if (pp.runs) {
            for (const TargetSpec& t : pp.targets) {
                sum += t.bytes;
            }
        }
    }
    EXPECT_EQ(p.totalBytes(), sum);
    // FP16: RT0, RT1, RT2 (8 bytes), depth/stencil (4), the two images (8 each) at 320x180.
    std::size_t shared = 0;
    for (const TargetSpec& t : p.shared) {
        shared += t.bytes;
    }
    EXPECT_EQ(shared, static_cast<std::size_t>(320 * 180) * (3 * 8 + 4 + 2 * 8));
}

} // namespace
} // namespace ppfx::deferred
