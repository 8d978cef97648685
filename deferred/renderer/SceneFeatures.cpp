#include "renderer/SceneFeatures.h"

#include <set>

namespace ppfx::deferred {

bool lightContributes(const SceneLight& light) {
    const bool black = light.colour.r <= 0.0f && light.colour.g <= 0.0f && light.colour.b <= 0.0f;
    return !black && light.intensity > 0.0f;
}

bool materialEmits(const SceneMaterial& m) {
    const bool colour = m.emissiveColour.r > 0.0f || m.emissiveColour.g > 0.0f || m.emissiveColour.b > 0.0f;
    // An emissive map only shows through a non-zero factor (glTF multiplies them); a light map adds on its
    // own.
    return colour || m.lightMap.present();
}

SceneFeatures analyseScene(const Scene& scene) {
    SceneFeatures f;
    std::set<int> used;
    for (const MeshInstance& inst : scene.instances()) {
        ++f.drawnInstances;
        used.insert(inst.material);
    }
    for (int index : used) {
        if (index < 0 || index >= static_cast<int>(scene.materials().size())) {
            continue;
        }
        const SceneMaterial& m = scene.materials()[static_cast<std::size_t>(index)];
        f.selfIllumination = f.selfIllumination || materialEmits(m);
        f.glow = f.glow || m.glow > 0.0f;
    }
    for (const SceneLight& l : scene.lights()) {
        if (!lightContributes(l)) {
            ++f.skippedLights;
            continue;
        }
        switch (l.type) {
        case LightType::Point:
            ++f.pointLights;
            break;
        case LightType::Spot:
            ++f.spotLights;
            break;
        case LightType::Directional:
            ++f.directionalLights;
            break;
        }
        if (l.projectiveTexture.present() && l.type != LightType::Directional) {
            ++f.projectiveLights;
        }
    }
    f.environment = scene.environment().has_value();
    return f;
}

} // namespace ppfx::deferred
