// Which #defines of the GBuffer über-shader (shaders/deferred/GBuffer.frag) a material needs: every absent
// map, zero factor or disabling pass flag removes its feature, so a scene compiles only the variants its
// materials use (the original's material interpretation, reference §4.2).
#pragma once

#include "renderer/RendererFile.h"
#include "scene/SceneMaterial.h"

#include <string>
#include <utility>
#include <vector>

namespace ppfx::deferred {

struct GBufferVariant {
    std::vector<std::pair<std::string, std::string>> defines; // in a fixed order, so equal sets compare equal
    bool needsTangents = false; // normal map or parallax: the mesh must bring tangents
    bool needsUv = false;

    // "DIFFUSE_MAP NORMAL_MAP ..." or "(plain)", the name explain and the viewer show.
    [[nodiscard]] std::string name() const;
    bool operator==(const GBufferVariant& o) const { return defines == o.defines; }
    bool operator<(const GBufferVariant& o) const { return defines < o.defines; }
};

// environment: the scene has an environment image (the reflection source of Fresnel materials without a
// ReflectionMap). meshHasTangents/meshHasUv: what the instance's geometry provides; a map that needs
// missing vertex data is left out rather than sampled with garbage coordinates.
GBufferVariant gbufferVariant(const SceneMaterial& m, const RendererPassDef& pass, bool environment,
                              bool meshHasUv, bool meshHasTangents);

} // namespace ppfx::deferred
