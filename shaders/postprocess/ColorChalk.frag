// Chalk: the pixel minus ColorScale.x times one neighbour plus ColorScale.y times the opposite one
// (TexelKernel[0], TexelKernel[1]): a strong directional difference that turns edges into chalk strokes.
// out = mix(c, c - S(K0) * ColorScale.x + S(K1) * ColorScale.y, EffectWeight). Alpha kept.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform vec2 TexelKernel[2];
uniform vec2 ColorScale;
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    vec3 a = texture(SourceColor, vTexCoord + TexelKernel[0]).rgb;
    vec3 b = texture(SourceColor, vTexCoord + TexelKernel[1]).rgb;
    vec3 o = c.rgb - a * ColorScale.x + b * ColorScale.y;
    fragColor = vec4(ppfx_blend(c.rgb, o, EffectWeight), c.a);
}
