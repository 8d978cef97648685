// A KHR_lights_punctual light as a scene describes it to GltfWriter. Units are glTF's: point and spot
// intensity in candela, directional in lux.
#pragma once

#include "scene/SceneLight.h"

#include <glm/glm.hpp>
#include <string>

namespace ppfx::deferred::testscenes {

struct LightDesc {
    std::string name;
    LightType type = LightType::Point;
    glm::vec3 colour{1.0f}; // linear
    float intensity = 1.0f;
    float range = 0.0f;                   // 0: unlimited (not written, as glTF's "undefined")
    float innerConeAngle = 0.0f;          // radians, spot
    float outerConeAngle = 0.7853981634f; // radians, spot (glTF's default pi/4)
};

} // namespace ppfx::deferred::testscenes
