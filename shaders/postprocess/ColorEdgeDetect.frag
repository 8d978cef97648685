// Edge detection: the absolute differences to four neighbours (TexelKernel[0..3]), each remapped by
// (d - 0.5) * 1.2 + 0.5, summed and weighted by LuminanceConvert, times 5 and clamped to [0,1]. Flat areas give
// -0.4 before the clamp (black), edges white. A negative LuminanceConvert inverts it (black outlines on white).
// Alpha kept.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform vec2 TexelKernel[4];
uniform vec3 LuminanceConvert;
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        vec3 n = texture(SourceColor, vTexCoord + TexelKernel[i]).rgb;
        sum += (abs(c.rgb - n) - 0.5) * 1.2 + 0.5;
    }
    float e = 5.0 * clamp(dot(LuminanceConvert, sum), 0.0, 1.0);
    fragColor = vec4(ppfx_blend(c.rgb, vec3(e), EffectWeight), c.a);
}
