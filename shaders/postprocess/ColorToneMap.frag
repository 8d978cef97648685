// Tone map: h = max(0, c - DeFogLevel * FogColor) * 2^ExposureLevel; h = h^GammaLevel (the exponent itself, as the
// original); rgb = mix(c, h, EffectWeight), alpha kept. BLOOM (BloomHDR4): c is SceneColor + the small blurred
// SourceColor magnified bilinearly (float weights), the mix is with SceneColor, alpha the scene's.
// Guards: the power of 0 is 0 for GammaLevel > 0 and 1 otherwise; 2^ExposureLevel, h and the power are limited to
// 3e38, so no finite input gives NaN or Inf in float (a half target still stores values above 65504 as Inf).
#include "common/postprocess.glsl"
#include "postprocess/BlurFamilySampling.glsl"

uniform sampler2D SourceColor;
#ifdef BLOOM
uniform sampler2D SceneColor;
#endif
uniform float ExposureLevel;
uniform float GammaLevel;
uniform float DeFogLevel;
uniform vec3 FogColor;
uniform float EffectWeight;

const float kBig = 3.0e38;

float gammaPow(float h) {
    if (h > 0.0) {
        return min(pow(h, GammaLevel), kBig);
    }
    return GammaLevel > 0.0 ? 0.0 : 1.0;
}

void main() {
#ifdef BLOOM
    vec4 c = blur_sample(SceneColor);
    vec3 hdr = c.rgb + blur_sample(SourceColor).rgb;
#else
    vec4 c = blur_sample(SourceColor);
    vec3 hdr = c.rgb;
#endif
    float exposure = exp2(min(ExposureLevel, 127.0));
    vec3 h = min(max(hdr - DeFogLevel * FogColor, 0.0) * exposure, kBig);
    h = vec3(gammaPow(h.r), gammaPow(h.g), gammaPow(h.b));
    fragColor = vec4(ppfx_blend(c.rgb, h, EffectWeight), c.a);
}
