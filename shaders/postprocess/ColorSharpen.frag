// Sharpen: a 3x3 convolution, Weight[i] at TexelKernel[i] (by default 9 at the centre, -1 around it; the
// weights sum to 1, so flat areas stay as they are). out = mix(c, sum, EffectWeight). Alpha kept.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform vec2 TexelKernel[9];
uniform float Weight[9];
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 9; ++i) {
        sum += Weight[i] * texture(SourceColor, vTexCoord + TexelKernel[i]).rgb;
    }
    fragColor = vec4(ppfx_blend(c.rgb, sum, EffectWeight), c.a);
}
