#include "renderer/GBufferVariant.h"

namespace ppfx::deferred {

std::string GBufferVariant::name() const {
    if (defines.empty()) {
        return "(plain)";
    }
    std::string s;
    for (const auto& d : defines) {
        if (!s.empty()) {
            s += ' ';
        }
        s += d.first;
    }
    return s;
}

GBufferVariant gbufferVariant(const SceneMaterial& m, const RendererPassDef& pass, bool environment,
                              bool meshHasUv, bool meshHasTangents) {
    GBufferVariant v;
    auto add = [&](const char* name) { v.defines.emplace_back(name, "1"); };
    auto map = [&](const TextureSlot& slot, const char* flag) {
        return slot.present() && meshHasUv && (flag == nullptr || !pass.hasFlag(flag));
    };
    const bool diffuseMap = map(m.diffuseMap, "NoDiffuseMap");
    if (diffuseMap) {
        add("DIFFUSE_MAP");
    }
    // MASK tests the base colour's alpha with or without a map; BLEND becomes screen-door transparency (a
    // deferred GBuffer holds one surface per pixel; see docs/formats.md, "Scenes").
    if (m.alphaMode == AlphaMode::Mask) {
        add("ALPHA_TEST");
    } else if (m.alphaMode == AlphaMode::Blend) {
        add("ALPHA_DITHER");
    }
    const bool black = m.specularColour.r <= 0.0f && m.specularColour.g <= 0.0f && m.specularColour.b <= 0.0f;
    const bool specular = !pass.hasFlag("NoSpecular") && (!black || m.metallicRoughnessMap.present());
    if (specular) {
        add("SPECULAR");
        if (map(m.metallicRoughnessMap, "NoSpecularMap")) {
            add("METALLIC_ROUGHNESS_MAP");
        }
    }
    const bool tangents = meshHasTangents && meshHasUv;
    if (tangents && m.normalMap.present() && m.normalMap.scale != 0.0f && !pass.hasFlag("NoNormalMap")) {
        add("NORMAL_MAP");
        v.needsTangents = true;
    }
    if (tangents && m.heightMap.present() && m.parallaxScale != 0.0f && !pass.hasFlag("NoParallax")) {
        add("PARALLAX");
        v.needsTangents = true;
    }
    if (map(m.occlusionMap, nullptr) && m.occlusionMap.scale > 0.0f) {
        add("OCCLUSION_MAP");
    }
    const bool emissive = m.emissiveColour.r > 0.0f || m.emissiveColour.g > 0.0f || m.emissiveColour.b > 0.0f;
    if (emissive) {
        add("EMISSIVE");
        if (map(m.emissiveMap, nullptr)) {
            add("EMISSIVE_MAP");
        }
    }
    if (map(m.lightMap, nullptr)) {
        add("LIGHT_MAP");
    }
    if (m.glow > 0.0f) {
        add("GLOW");
        if (map(m.glowMap, nullptr)) {
            add("GLOW_MAP");
        }
    }
    // Reflection: a sphere map of the material, else the scene's environment (as a cube map), mixed in by the
    // Fresnel term when the material has an index of refraction.
    const bool fresnel = m.indexOfRefraction > 0.0f && !pass.hasFlag("NoFresnelReflection");
    const bool sphereMap = map(m.reflectionMap, "NoReflectionMap");
    if (sphereMap) {
        add("SPHERE_REFLECTION_MAP");
    } else if (fresnel && environment && !pass.hasFlag("NoReflectionMap")) {
        add("CUBE_REFLECTION_MAP");
    }
    if (fresnel && (sphereMap || environment)) {
        add("FRESNEL_REFLECTION");
    }
    v.needsUv = diffuseMap || specular || v.needsTangents || sphereMap;
    return v;
}

} // namespace ppfx::deferred
