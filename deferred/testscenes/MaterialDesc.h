// A material as a scene describes it to GltfWriter: glTF's metallic-roughness inputs, the extensions ppfx
// reads, and the seed's `extras` (see scene/SceneLoader.h). The same struct is what a scene reports back, so
// a test compares the loaded SceneMaterial with exactly what was written.
#pragma once

#include "scene/SceneMaterial.h"

#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace ppfx::deferred::testscenes {

struct MaterialDesc {
    std::string name;
    // glTF's defaults, so a desc that sets nothing writes glTF's default material.
    glm::vec4 baseColour{1.0f}; // linear RGBA
    float metallic = 1.0f;
    float roughness = 1.0f;
    glm::vec3 emissive{0.0f};      // emissiveFactor, each in [0, 1] as glTF demands
    float emissiveStrength = 1.0f; // KHR_materials_emissive_strength, written only when not 1
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;

    // glTF texture indices (GltfWriter::addTexture), -1 for none.
    int baseColourTexture = -1;
    int metallicRoughnessTexture = -1;
    int normalTexture = -1;
    float normalScale = 1.0f;
    int emissiveTexture = -1;
    int occlusionTexture = -1;

    // extras: written only when set, so the loader's defaults stay observable.
    int heightMap = -1;
    int glowMap = -1;
    int lightMap = -1;
    int reflectionMap = -1;
    std::optional<float> glow;
    std::optional<float> parallaxScale;
    std::optional<float> indexOfRefraction;
    std::optional<float> fresnelReflectionPower;

    // emissiveFactor * strength, what the loader puts into SceneMaterial::emissiveColour.
    [[nodiscard]] glm::vec3 emissiveColour() const { return emissive * emissiveStrength; }
};

} // namespace ppfx::deferred::testscenes
