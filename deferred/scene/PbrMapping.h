// glTF metallic-roughness -> the seed's Blinn-Phong inputs. One place for the formulas, used by the loader
// for the material factors and by the CPU references; the GBuffer shader repeats them per texel.
//
//   diffuse colour    = baseColor.rgb * (1 - metallic)   metals have no diffuse lobe
//   specular colour   = mix(0.04, baseColor.rgb, metallic) dielectrics reflect 4 % (F0 of IOR 1.5), metals
//                                                          reflect their base colour
//   specular exponent = clamp(2 / roughness^4 - 2, 1, 2048)
//                       GGX uses alpha = roughness^2; the Blinn-Phong lobe with the same peak width has
//                       n = 2 / alpha^2 - 2 (Walter et al. 2007). 2048 caps roughness 0 (a mirror would be
//                       infinite) at what fp16 RT2 still stores exactly; 1 keeps roughness 1 a broad lobe.
//   opacity           = baseColor.a
//   emissive colour   = emissiveFactor * emissive_strength
//   ambient occlusion = 1 + strength * (occlusion.r - 1)   (glTF's formula)
#pragma once

#include <glm/glm.hpp>

namespace ppfx::deferred {

constexpr float kDielectricSpecular = 0.04f;
constexpr float kMinSpecularExponent = 1.0f;
constexpr float kMaxSpecularExponent = 2048.0f;

glm::vec3 diffuseFromPbr(const glm::vec3& baseColour, float metallic);
glm::vec3 specularFromPbr(const glm::vec3& baseColour, float metallic);
float specularExponentFromRoughness(float roughness);
float occlusionFromPbr(float occlusionSample, float strength);

} // namespace ppfx::deferred
