// A KHR_lights_punctual light placed by its node. Units are glTF's: point and spot intensity in candela,
// directional in lux; range 0 means unlimited (glTF's "undefined").
#pragma once

#include "scene/SceneMaterial.h"

#include <glm/glm.hpp>
#include <string>

namespace ppfx::deferred {

enum class LightType { Point, Spot, Directional };

struct SceneLight {
    std::string name;
    LightType type = LightType::Point;
    glm::vec3 colour{1.0f}; // linear
    float intensity = 1.0f;
    float range = 0.0f;
    float innerConeAngle = 0.0f;            // radians, spot
    float outerConeAngle = 0.7853981634f;   // radians, spot
    glm::vec3 position{0.0f};               // world
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // world, unit; the node's -Z
    glm::mat4 world{1.0f};
    // extras.ProjectiveTexture: the seed's projective spot (2D map) and point lights (sRGB, as the seed).
    TextureSlot projectiveTexture;
};

} // namespace ppfx::deferred
