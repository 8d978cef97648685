// GBufferDebug: one GBuffer view instead of the image (deferred/renderer/GBufferLayout.h lists them). Colours
// as stored; normals as n * 0.5 + 0.5; depth divided by the far distance; the specular exponent divided by
// its maximum 2048.
#include "deferred/gbuffer.glsl"

uniform sampler2D uTarget;
uniform float uFar;

out vec4 fragColor;

void main() {
    vec4 t = texelFetch(uTarget, ivec2(gl_FragCoord.xy), 0);
#if defined(VIEW_Albedo) || defined(VIEW_SpecularColor) || defined(VIEW_SelfIllumination)
    vec3 c = t.rgb;
#elif defined(VIEW_AO) || defined(VIEW_Glow)
    vec3 c = vec3(t.a);
#elif defined(VIEW_SpecularExponent)
    vec3 c = vec3(t.a / 2048.0);
#elif defined(VIEW_Normals)
    vec3 c = t.b > 0.0 ? gbuffer_decodeNormal(t.rg) * 0.5 + 0.5 : vec3(0.0);
#elif defined(VIEW_Depth)
    vec3 c = vec3(t.b / max(uFar, 1e-30));
#else
#error GBufferDebug.frag is built with one VIEW_<name> define of a GBuffer view
#endif
    fragColor = vec4(c, 1.0);
}
