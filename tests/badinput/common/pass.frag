// A valid pass for the bad-input corpus: the cases break the files around it.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    fragColor = vec4(ppfx_blend(c.rgb, c.bgr, EffectWeight), c.a);
}
