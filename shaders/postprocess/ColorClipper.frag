// Clipper: every colour channel is clipped to [MinColor, MaxColor]. The clamp is written as min(max(c, Min),
// Max), so an inverted range (Min > Max) gives Max instead of GLSL's undefined clamp. The fourth components
// are not applied (colour effects keep alpha; the original's defaults would have forced alpha to 1).
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 TargetDimension; // filled by the runtime
uniform vec4 MinColor;
uniform vec4 MaxColor;
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    vec3 clipped = min(max(c.rgb, MinColor.rgb), MaxColor.rgb);
    fragColor = vec4(ppfx_blend(c.rgb, clipped, EffectWeight), c.a);
}
