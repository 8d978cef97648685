// Waves: every pixel p (pixels of the target) shows the source at
// (p.x + cos(p.y Offset.y + Timer Speed.y) Scale.y, p.y + sin(p.x Offset.x + Timer Speed.x) Scale.x):
// a wobble of Scale pixels, Offset radians per pixel, moving at Speed radians per second. Samples fall
// between texels: filtered with float weights. Alpha kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform float Timer;
uniform vec2 Offset;
uniform vec2 Speed;
uniform vec2 Scale;
uniform vec2 TargetDimension;
uniform float EffectWeight;

void main() {
    vec2 p = vTexCoord * TargetDimension;
    vec4 c = ppfx_bilinearClamp(SourceColor, vTexCoord);
    vec2 q = vec2(p.x + cos(p.y * Offset.y + Timer * Speed.y) * Scale.y,
                  p.y + sin(p.x * Offset.x + Timer * Speed.x) * Scale.x);
    vec3 o = ppfx_bilinearClamp(SourceColor, q / TargetDimension).rgb;
    fragColor = vec4(ppfx_blend(c.rgb, o, EffectWeight), c.a);
}
