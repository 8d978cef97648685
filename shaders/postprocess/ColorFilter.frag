// Colour filter: the colour is multiplied by Filter.rgb. Filter is a Float4 as in the original; its fourth
// component is not applied (colour effects keep alpha, docs/effects.md).
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 TargetDimension; // filled by the runtime
uniform vec4 Filter;
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    fragColor = vec4(ppfx_blend(c.rgb, c.rgb * Filter.rgb, EffectWeight), c.a);
}
