// Reinhard's photographic operator with the guards of deferred/math/ToneMapping.h (the float64 reference):
// negative and NaN channels count as 0, Lavg is clamped to [1e-4, FLT_MAX], key to [0, FLT_MAX], the white
// level floored at 1e-30, and Ls / Lw^2 evaluated as (Ls / Lw) / Lw so nothing overflows.
#pragma once

#include "common/finite.glsl"

// Named as the EndHDR pass's parameters and the ColorEndHDR material's, so the renderer and the effect
// library share these shaders.
uniform vec3 LuminanceConvert;
uniform float Key;
uniform float WhiteLevel;
uniform float AverageLuminance; // the adapted log-average (or the fixed value)

const float kFloatMax = 3.4028235e38;

float tonemap_clampOr(float v, float lo, float hi) {
    return ppfx_clampOr(v, lo, hi);
}

vec3 tonemap_sanitise(vec3 c) {
    return vec3(tonemap_clampOr(c.r, 0.0, kFloatMax), tonemap_clampOr(c.g, 0.0, kFloatMax),
                tonemap_clampOr(c.b, 0.0, kFloatMax));
}

// The factor the colour is multiplied by: Ld / L (LuminanceRatio) or Ld (ORIGINAL_COLOUR_SCALING).
float tonemap_factor(vec3 c) {
    float key = tonemap_clampOr(Key, 0.0, kFloatMax);
    float avg = tonemap_clampOr(AverageLuminance, 1e-4, kFloatMax);
    float white = tonemap_clampOr(WhiteLevel, 1e-30, kFloatMax);
    float k = key / avg;
    float l = min(dot(c, LuminanceConvert), kFloatMax);
    float ls = k * l;
    float w = max(k * white, 1e-30);
    float ratio = (1.0 + (ls / w) / w) / (1.0 + ls);
#ifdef ORIGINAL_COLOUR_SCALING
    return ls * ratio;
#else
    return k * ratio;
#endif
}

vec3 tonemap(vec3 hdr) {
    vec3 c = tonemap_sanitise(hdr);
    return clamp(c * tonemap_factor(c), 0.0, 1.0);
}
