// DepthFog (reference §4.12; formulas and guards: deferred/math/Fog.h): the surviving fraction f from the
// linear view depth over the far distance, written as (1 - f) * FogColor for the blend One,
// OneMinusSrcAlpha. The background (depth 0) gets no fog in every mode. Variants: FOG_LINEAR, FOG_EXP,
// FOG_EXP2.
#include "common/finite.glsl"

uniform sampler2D uRT1;
uniform vec4 uFogColour;
uniform float uFogStart;
uniform float uFogEnd;
uniform float uFogDensity;
uniform float uFar;
uniform float uFloatMax;

out vec4 fragColor;

float clampOr(float v, float lo, float hi) {
    return ppfx_clampOr(v, lo, hi);
}

float fogFactor(float d) {
    if (ppfx_isNan(d) || d <= 0.0) {
        return 1.0;
    }
#ifdef FOG_LINEAR
    float start = clampOr(uFogStart, -uFloatMax, uFloatMax);
    float end = clampOr(uFogEnd, -uFloatMax, uFloatMax);
    float range = end - start;
    if (range <= 0.0) {
        return d < end ? 1.0 : 0.0;
    }
    return clamp((end - d) / range, 0.0, 1.0);
#else
    if (ppfx_isNan(uFogDensity) || uFogDensity <= 0.0) {
        return 1.0;
    }
    float x = d * uFogDensity;
#ifdef FOG_EXP2
    return exp(-(x * x));
#else
    return exp(-x);
#endif
#endif
}

void main() {
    float z = texelFetch(uRT1, ivec2(gl_FragCoord.xy), 0).b;
    float d = (!ppfx_isNan(z) && z > 0.0) ? z / max(uFar, 1.17549435e-38) : 0.0;
    float fog = 1.0 - ppfx_clampOr(fogFactor(d), 0.0, 1.0);
    fragColor = fog * uFogColour;
}
