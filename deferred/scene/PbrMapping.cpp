#include "scene/PbrMapping.h"

#include <algorithm>
#include <cmath>

namespace ppfx::deferred {

glm::vec3 diffuseFromPbr(const glm::vec3& baseColour, float metallic) {
    return baseColour * (1.0f - std::clamp(metallic, 0.0f, 1.0f));
}

glm::vec3 specularFromPbr(const glm::vec3& baseColour, float metallic) {
    return glm::mix(glm::vec3(kDielectricSpecular), baseColour, std::clamp(metallic, 0.0f, 1.0f));
}

float specularExponentFromRoughness(float roughness) {
    const float r = std::clamp(roughness, 0.0f, 1.0f);
    const float r4 = r * r * r * r;
    // Below this r^4 the exponent exceeds the cap anyway; testing first avoids dividing by zero.
    if (r4 <= 2.0f / (kMaxSpecularExponent + 2.0f)) {
        return kMaxSpecularExponent;
    }
    return std::clamp(2.0f / r4 - 2.0f, kMinSpecularExponent, kMaxSpecularExponent);
}

float occlusionFromPbr(float occlusionSample, float strength) {
    return 1.0f + strength * (occlusionSample - 1.0f);
}

} // namespace ppfx::deferred
