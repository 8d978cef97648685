// A material as the Blinn-Phong GBuffer pass reads it: glTF's metallic-roughness inputs already mapped (see
// PbrMapping.h for the formulas, which the shaders repeat per texel), plus the seed's features that glTF
// lacks, taken from the material's `extras`.
#pragma once

#include <glm/glm.hpp>
#include <string>

namespace ppfx::deferred {

enum class AlphaMode { Opaque, Mask, Blend };

// A material's use of a scene texture. texture is an index into Scene::textures(), -1 when the slot is empty.
struct TextureSlot {
    int texture = -1;
    bool srgb = false;  // colour map (sRGB -> linear when sampled) or data map (sampled as stored)
    float scale = 1.0f; // normalTexture.scale, occlusionTexture.strength; 1 elsewhere

    [[nodiscard]] bool present() const { return texture >= 0; }
};

struct SceneMaterial {
    std::string name;

    // glTF's inputs, kept so a shader can apply the mapping per texel of metallicRoughnessMap.
    glm::vec4 baseColour{1.0f}; // linear RGBA
    float metallic = 1.0f;
    float roughness = 1.0f;

    // Blinn-Phong inputs for the material as a whole (the factors; maps modulate them per texel).
    glm::vec3 diffuseColour{1.0f};   // baseColour.rgb * (1 - metallic)
    glm::vec3 specularColour{0.04f}; // mix(0.04, baseColour.rgb, metallic)
    float specularExponent = 1.0f;   // clamp(2 / roughness^4 - 2, 1, 2048)
    float opacity = 1.0f;            // baseColour.a
    glm::vec3 emissiveColour{0.0f};  // emissiveFactor * KHR_materials_emissive_strength

    TextureSlot diffuseMap;           // baseColorTexture (sRGB)
    TextureSlot metallicRoughnessMap; // B = metallic, G = roughness (data)
    TextureSlot normalMap;            // tangent space (data), scale = normalTexture.scale
    TextureSlot emissiveMap;          // sRGB
    TextureSlot occlusionMap;         // R channel (data), scale = occlusionTexture.strength

    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f; // used for Mask only
    bool doubleSided = false; // drawn twice with flipped normals (seed)

    // The seed's parameters glTF has no word for, from `extras` (names as in the seed).
    TextureSlot heightMap;               // extras.HeightMap (data), for parallax mapping
    float parallaxScale = 0.04f;         // extras.ParallaxScale
    TextureSlot lightMap;                // extras.LightMap (sRGB), uses TEXCOORD_0
    float glow = 0.0f;                   // extras.Glow, glow factor into RT3.a
    TextureSlot glowMap;                 // extras.GlowMap (data, R channel)
    TextureSlot reflectionMap;           // extras.ReflectionMap (sRGB), spherical or lat-long
    float indexOfRefraction = 0.0f;      // extras.IndexOfRefraction or KHR_materials_ior; 0 = no Fresnel term
    float fresnelReflectionPower = 5.0f; // extras.FresnelReflectionPower
};

} // namespace ppfx::deferred
