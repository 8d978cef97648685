// Sepia toning: the colour is tinted by LightColor, desaturated towards its grey value by Desat, then moved
// towards a DarkColor..LightColor ramp indexed by that grey value, by Toned. Alpha kept.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform float Desat;
uniform float Toned;
uniform vec3 LightColor;
uniform vec3 DarkColor;
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    vec3 lit = LightColor * c.rgb;
    float grey = dot(vec3(0.3, 0.59, 0.11), lit);
    vec3 muted = mix(lit, vec3(grey), Desat);
    vec3 toned = mix(DarkColor, LightColor, grey);
    vec3 result = mix(muted, toned, Toned);
    fragColor = vec4(ppfx_blend(c.rgb, result, EffectWeight), c.a);
}
