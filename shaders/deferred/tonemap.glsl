// Reinhard's photographic operator with the guards of deferred/math/ToneMapping.h (the float64 reference):
// negative and NaN channels count as 0, Lavg is clamped to [1e-4, FLT_MAX], key to [0, FLT_MAX], the white
// level floored at 1e-30, and Ls / Lw^2 evaluated as (Ls / Lw) / Lw so nothing overflows.
#pragma once

#include "deferred/finite.glsl"

uniform vec3 uLuminanceWeights;
uniform float uKey;
uniform float uWhiteLevel;
uniform float uAverageLuminance; // the adapted log-average (or the fixed AverageLuminance)
uniform float uFloatMax;         // 3.4028235e38

float tonemap_clampOr(float v, float lo, float hi) {
    return ppfx_clampOr(v, lo, hi);
}

vec3 tonemap_sanitise(vec3 c) {
    return vec3(tonemap_clampOr(c.r, 0.0, uFloatMax), tonemap_clampOr(c.g, 0.0, uFloatMax),
                tonemap_clampOr(c.b, 0.0, uFloatMax));
}

// The factor the colour is multiplied by: Ld / L (LuminanceRatio) or Ld (ORIGINAL_COLOUR_SCALING).
float tonemap_factor(vec3 c) {
    float key = tonemap_clampOr(uKey, 0.0, uFloatMax);
    float avg = tonemap_clampOr(uAverageLuminance, 1e-4, uFloatMax);
    float white = tonemap_clampOr(uWhiteLevel, 1e-30, uFloatMax);
    float k = key / avg;
    float l = min(dot(c, uLuminanceWeights), uFloatMax);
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
