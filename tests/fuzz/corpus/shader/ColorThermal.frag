// Thermal vision: luminance dot(rgb, LuminanceConvert) picks one of seven false colours, from dark blue
// (below 0.1) to red (0.8 and above). Each band includes its lower bound, and the last one is what every
// value not below 0.8 gets (the original tested > 0.8, so exactly 0.8, and NaN, got no colour at all). Alpha
// kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 TargetDimension; // filled by the runtime
uniform vec3 LuminanceConvert;
uniform float EffectWeight;

vec3 band(float i) {
    if (i < 0.1) {
        return vec3(0.0, 0.0, 0.5);
    } else if (i < 0.3) {
        return vec3(0.5, 0.5, 1.0);
    } else if (i < 0.5) {
        return vec3(0.0, 0.5, 0.0);
    } else if (i < 0.6) {
        return vec3(0.5, 1.0, 0.5);
    } else if (i < 0.7) {
        return vec3(1.0, 1.0, 0.0);
    } else if (i < 0.8) {
        return vec3(1.0, 0.5, 0.0);
    }
    return vec3(1.0, 0.0, 0.0);
}

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    // c (1 - w) + band w rather than mix(): exactly the band at w = 1 even for huge inputs, where c + (band -
    // c) w would cancel to 0.
    vec3 b = band(dot(c.rgb, LuminanceConvert));
    fragColor = vec4(c.rgb * (1.0 - EffectWeight) + b * EffectWeight, c.a);
}
