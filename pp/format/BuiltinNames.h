// The one vocabulary of names the runtime fills or reads (SPEC §3). Listed once here and once in
// docs/formats.md; nothing else in the engine spells them.
#pragma once

#include <string_view>

namespace ppfx::builtin {

inline constexpr std::string_view SourceColor = "SourceColor"; // texture: previous pass output
inline constexpr std::string_view SceneColor = "SceneColor";   // texture: the chain's input image
inline constexpr std::string_view ScaleX = "ScaleX";           // annotation: target size / source size
inline constexpr std::string_view ScaleY = "ScaleY";
inline constexpr std::string_view fScaleX = "fScaleX"; // the seed's spelling of the same
inline constexpr std::string_view fScaleY = "fScaleY";
inline constexpr std::string_view PixelKernel = "PixelKernel"; // float2[n], pixels of the sampled texture
inline constexpr std::string_view TexelKernel = "TexelKernel"; // float2[n], filled by the runtime
inline constexpr std::string_view TargetDimension = "TargetDimension"; // float2, filled: size of the target
inline constexpr std::string_view EffectWeight = "EffectWeight";       // float, 1 when undeclared
inline constexpr std::string_view Timer = "Timer";                     // float seconds, driven by classes

// Uniforms of the shader contract that are not material parameters: sizes in pixels, so sampler2D shaders can
// find pixel coordinates and sampler2DRect shaders normalized ones.
inline constexpr std::string_view SourceSizeUniform = "ppfx_SourceSize";
inline constexpr std::string_view SceneSizeUniform = "ppfx_SceneSize";

// The output rule's uniforms (shaders/common/output.glsl), which the runtime sets in every step it wraps.
inline constexpr std::string_view OutputLimitUniform = "ppfx_OutputLimit";
inline constexpr std::string_view DitherAmplitudeUniform = "ppfx_DitherAmplitude";
inline constexpr std::string_view DitherSaltUniform = "ppfx_DitherSalt";

} // namespace ppfx::builtin
