// Diagonal blur: the pixel and four taps (TexelKernel[0..3]), summed and divided by ColorScale.
// ColorScale 5 is the mean of the five; the original's 4 made flat areas 25 % brighter [QUIRK, changed].
// out = mix(c, (c + sum S(K_i)) / ColorScale, EffectWeight). Alpha kept.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform vec2 TexelKernel[4];
uniform float ColorScale;
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    vec3 sum = c.rgb;
    for (int i = 0; i < 4; ++i) {
        sum += texture(SourceColor, vTexCoord + TexelKernel[i]).rgb;
    }
    // ColorScale 0 would divide by zero: the quotient is then taken as 0 (no Inf or NaN).
    vec3 o = ColorScale != 0.0 ? sum / ColorScale : vec3(0.0);
    fragColor = vec4(ppfx_blend(c.rgb, o, EffectWeight), c.a);
}
