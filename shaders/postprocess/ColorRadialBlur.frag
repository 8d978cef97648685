// Radial blur: the mean of 14 copies of the picture zoomed about WarpPoint (pixels of the target, (0,0) =
// lower-left) by s_i = BlurStart + BlurWidth * i / 13, i = 0..13 (by default 1 down to 0.8): pixel p shows
// mean_i S(WarpPoint + (p - WarpPoint) s_i). The original mixed pixels with a normalized WarpPoint, so it
// always zoomed about the lower-left corner [BUG, fixed]: here all is in pixels, and the pixel at WarpPoint
// stays as it is. Samples fall between texels: filtered with float weights. Alpha kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 WarpPoint;
uniform float BlurStart;
uniform float BlurWidth;
uniform vec2 TargetDimension;
uniform float EffectWeight;

void main() {
    vec2 p = vTexCoord * TargetDimension;
    vec4 c = ppfx_bilinearClamp(SourceColor, vTexCoord);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 14; ++i) {
        float s = BlurStart + BlurWidth * float(i) / 13.0;
        sum += ppfx_bilinearClamp(SourceColor, (WarpPoint + (p - WarpPoint) * s) / TargetDimension).rgb;
    }
    fragColor = vec4(ppfx_blend(c.rgb, sum / 14.0, EffectWeight), c.a);
}
