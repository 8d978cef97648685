// Squisher: every colour channel is clipped to [MinColor, MaxColor] and that range stretched to [0, 1]. Where
// a channel's range is empty (|Max - Min| < 1e-6) the stretch is a step: 1 above Min, 0 at or below (the
// limit of an ever narrower ramp), instead of 0/0. The fourth components are not applied: alpha is kept (the
// original computed (1 - 1) / (1 - 1) for it with its own defaults: NaN).
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 TargetDimension; // filled by the runtime
uniform vec4 MinColor;
uniform vec4 MaxColor;
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    vec3 range = MaxColor.rgb - MinColor.rgb;
    vec3 clipped = min(max(c.rgb, MinColor.rgb), MaxColor.rgb);
    vec3 step01 = vec3(greaterThan(c.rgb, MinColor.rgb));
    bvec3 empty = lessThan(abs(range), vec3(1e-6));
    vec3 stretched = (clipped - MinColor.rgb) / mix(range, vec3(1.0), vec3(empty));
    vec3 result = mix(stretched, step01, vec3(empty));
    fragColor = vec4(ppfx_blend(c.rgb, result, EffectWeight), c.a);
}
