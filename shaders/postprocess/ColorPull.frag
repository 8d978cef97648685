// Pull: within WarpDimension / 4 pixels of WarpPoint (pixels of the target, (0,0) = lower-left) the picture is
// pulled towards (WarpScale < 0) or pushed away from (WarpScale > 0) the point. With d = |p - WarpPoint|,
// r = WarpDimension / 4 and k = ((r - d) / r / 1.5)^2, the pixel p shows the source at p + (p - WarpPoint) k
// WarpScale. At the centre k = 4/9, so WarpScale below -2.25 point-mirrors the middle (the default -5 does:
// kept, it is the effect's look). Samples fall between texels: filtered with float weights. Alpha kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 WarpPoint;
uniform float WarpScale;
uniform float WarpDimension;
uniform vec2 TargetDimension;
uniform float EffectWeight;

void main() {
    vec2 p = vTexCoord * TargetDimension;
    vec4 c = ppfx_bilinearClamp(SourceColor, vTexCoord);
    float reach = WarpDimension / 4.0;
    vec2 rel = p - WarpPoint;
    float d = length(rel);
    vec3 o = c.rgb;
    if (d < reach) { // never true for reach <= 0: no division by zero
        float k = (reach - d) / reach / 1.5;
        k *= k;
        o = ppfx_bilinearClamp(SourceColor, (p + rel * k * WarpScale) / TargetDimension).rgb;
    }
    fragColor = vec4(ppfx_blend(c.rgb, o, EffectWeight), c.a);
}
