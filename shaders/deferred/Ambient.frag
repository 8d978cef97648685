// Ambient (reference §4.3): the ambient light on the albedo, times the AO, plus the self-illumination, over
// the pixels the GBuffer covered (stencil != 1; the background is left as it is).
#include "deferred/gbuffer.glsl"

uniform sampler2D uRT0;
uniform sampler2D uRT3;
uniform sampler2D uRT1;
uniform vec3 uAmbientColour;

out vec4 fragColor;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
#ifdef NO_STENCIL
    if (!(texelFetch(uRT1, p, 0).b > 0.0)) {
        discard; // the background: no surface here
    }
#endif
    vec3 c = uAmbientColour;
#if defined(ALBEDO) || defined(AMBIENT_OCCLUSION)
    vec4 rt0 = texelFetch(uRT0, p, 0);
#endif
#ifdef ALBEDO
    c *= rt0.rgb;
#endif
#ifdef AMBIENT_OCCLUSION
    c *= clamp(rt0.a, 0.0, 1.0);
#endif
#ifdef SELF_ILLUMINATION
    c += texelFetch(uRT3, p, 0).rgb;
#endif
    fragColor = vec4(c, 1.0);
}
