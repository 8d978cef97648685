// Brighten: the colour is blended towards BlendColor by Opacity. The blend may not push a channel above white
// (the original's min(.., 1)), but a channel that already was above white (float chains) is not pulled down
// to it: the cap is max(1, c). In 8-bit chains that is the original's clamp exactly. Alpha kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 TargetDimension; // filled by the runtime
uniform vec3 BlendColor;
uniform float Opacity;
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    vec3 blended = c.rgb * (1.0 - Opacity) + BlendColor * Opacity;
    vec3 result = min(blended, max(c.rgb, vec3(1.0)));
    fragColor = vec4(ppfx_blend(c.rgb, result, EffectWeight), c.a);
}
