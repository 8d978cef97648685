// Sepia by a 3x4 colour matrix: row k of the matrix is TintColor[k] (rgb weights, then an offset in a), and
// every output channel is computed from the original colour: out_k = dot(TintColor[k].rgb, c.rgb) +
// TintColor[k].a. (The original overwrote red before computing green from it, and so on.) Alpha kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 TargetDimension; // filled by the runtime
uniform vec4 TintColor[3];
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    vec3 toned;
    for (int k = 0; k < 3; ++k) {
        toned[k] = dot(TintColor[k].rgb, c.rgb) + TintColor[k].a;
    }
    fragColor = vec4(ppfx_blend(c.rgb, toned, EffectWeight), c.a);
}
