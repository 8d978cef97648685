// Negative image: 1 - c per colour channel. Alpha is coverage, not colour: it is kept (the original inverted it,
// which turned an opaque picture transparent in RGBA chains).
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    fragColor = vec4(ppfx_blend(c.rgb, vec3(1.0) - c.rgb, EffectWeight), c.a);
}
