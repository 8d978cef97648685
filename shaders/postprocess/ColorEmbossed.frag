// Emboss: StartColor minus ColorScale.x times one neighbour plus ColorScale.y times the opposite one
// (TexelKernel[0], TexelKernel[1]), turned grey by the mean of its channels: a relief lit from one side.
// out.rgb = mix(c, mean(o), EffectWeight). Alpha kept (the original wrote 1 - 2 a0 + 2 a1).
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform vec2 TexelKernel[2];
uniform vec3 StartColor;
uniform vec2 ColorScale;
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    vec3 a = texture(SourceColor, vTexCoord + TexelKernel[0]).rgb;
    vec3 b = texture(SourceColor, vTexCoord + TexelKernel[1]).rgb;
    vec3 o = StartColor - a * ColorScale.x + b * ColorScale.y;
    float grey = (o.r + o.g + o.b) / 3.0;
    fragColor = vec4(ppfx_blend(c.rgb, vec3(grey), EffectWeight), c.a);
}
