// What a scene needs from the renderer, decided once on the CPU before any GL work: the plan stage reads it
// to leave out passes, shader variants and targets the scene has no use for (SPEC §0's third promise).
#pragma once

#include "scene/Scene.h"

#include <string>
#include <vector>

namespace ppfx::deferred {

struct SceneFeatures {
    int drawnInstances = 0;
    int pointLights = 0; // lights that can add light: colour and intensity not zero
    int spotLights = 0;
    int directionalLights = 0;
    int projectiveLights = 0;      // of those, with extras.ProjectiveTexture
    int skippedLights = 0;         // black or zero-intensity lights
    bool selfIllumination = false; // some drawn material writes RT3.rgb (emissive colour or map, light map)
    bool glow = false;             // some drawn material writes RT3.a (Glow factor above 0)
    bool environment = false;      // a lat-long environment image is loaded

    [[nodiscard]] int lights() const { return pointLights + spotLights + directionalLights; }
};

// A light contributes nothing (and is skipped with its reason) when its colour or intensity is zero.
bool lightContributes(const SceneLight& light);
bool materialEmits(const SceneMaterial& m);

SceneFeatures analyseScene(const Scene& scene);

} // namespace ppfx::deferred
