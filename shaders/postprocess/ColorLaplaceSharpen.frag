// Laplace sharpening: adds EffectWeight times the weighted taps (Weight[i] at TexelKernel[i]; by default
// 4c - N - S - E - W, the negative Laplacian) to the pixel. out = c + EffectWeight * sum, which is
// mix(c, c + sum, EffectWeight): the original's "not a lerp" is the same blend. Alpha kept.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform vec2 TexelKernel[5];
uniform float Weight[5];
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 5; ++i) {
        sum += Weight[i] * texture(SourceColor, vTexCoord + TexelKernel[i]).rgb;
    }
    fragColor = vec4(c.rgb + EffectWeight * sum, c.a);
}
