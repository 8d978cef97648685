// Grey image: the luminance dot(c.rgb, LuminanceConvert) in every colour channel; alpha kept.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform vec3 LuminanceConvert;
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    float y = dot(c.rgb, LuminanceConvert);
    fragColor = vec4(ppfx_blend(c.rgb, vec3(y), EffectWeight), c.a);
}
