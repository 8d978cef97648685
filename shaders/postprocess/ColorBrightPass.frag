// Bright pass: x = max(c, 0) * MiddleGray / (Luminance + 0.001); y = max(x * (1 + x / WhiteCutoff^2) - 5, 0);
// out = y / (10 + y), mixed with c by EffectWeight; alpha kept. GLOW_MASK (BrightGlowPass): out = (x * (1 - a), 1)
// with the scene's alpha a as an inverse mask, clamped to [0, 1], no EffectWeight.
// Guards (a finite input never gives NaN or Inf): negative colours count as 0; Luminance + 0.001 and
// WhiteCutoff^2 are at least 1e-6 and 1e-12; y is limited to 1e30 (the curve is 1 there to float precision).
#include "common/postprocess.glsl"
#include "postprocess/BlurFamilySampling.glsl"

uniform sampler2D SourceColor;
uniform float Luminance;
uniform float MiddleGray;
uniform float WhiteCutoff;
#ifndef GLOW_MASK
uniform float EffectWeight;
#endif

void main() {
    vec4 c = blur_sample(SourceColor);
    vec3 x = max(c.rgb, 0.0) * (MiddleGray / max(Luminance + 0.001, 1e-6));
    vec3 y = x * (1.0 + x / max(WhiteCutoff * WhiteCutoff, 1e-12));
    y = min(max(y - 5.0, 0.0), 1e30);
    vec3 bright = y / (10.0 + y);
#ifdef GLOW_MASK
    fragColor = vec4(bright * clamp(1.0 - c.a, 0.0, 1.0), 1.0);
#else
    fragColor = vec4(ppfx_blend(c.rgb, bright, EffectWeight), c.a);
#endif
}
