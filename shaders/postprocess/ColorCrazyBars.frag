// Crazy bars: horizontal colour bars. With v the height in the target (0 at the bottom, 1 at the top) and T
// the Timer (seconds), red is multiplied by 2 sin(1000 s v + T), green by 2 cos(2000 s v + T) and blue by 2
// sin(3000 s v + T), s = ColorScaleY. Negative results stay in float chains. Alpha kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform float ColorScaleY;
uniform float Timer;
uniform vec2 TargetDimension;
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    // The pixel position in pixels (gl_FragCoord is exactly vTexCoord * TargetDimension at pixel centres).
    float v = gl_FragCoord.y / max(TargetDimension.y, 1.0);
    float a = ColorScaleY * v;
    vec3 bars = 2.0 * vec3(sin(1000.0 * a + Timer), cos(2000.0 * a + Timer), sin(3000.0 * a + Timer));
    fragColor = vec4(ppfx_blend(c.rgb, c.rgb * bars, EffectWeight), c.a);
}
