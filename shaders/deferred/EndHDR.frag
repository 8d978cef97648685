// EndHDR's final pass (reference §4.16 E): Reinhard tone mapping with the adapted log-average, the bloom
// added, the display gamma. Variants: TONE_MAPPING, BLOOM, GAMMA_CORRECTION, ORIGINAL_COLOUR_SCALING.
#include "deferred/tonemap.glsl"

uniform sampler2D uImage;
uniform sampler2D uBloom;
uniform float uBloomFactor;
uniform float uInverseGamma;

out vec4 fragColor;

void main() {
    vec4 hdr = texelFetch(uImage, ivec2(gl_FragCoord.xy), 0);
#ifdef TONE_MAPPING
    vec3 ldr = tonemap(hdr.rgb);
#else
    vec3 ldr = clamp(tonemap_sanitise(hdr.rgb), 0.0, 1.0);
#endif
    float alpha = clamp(tonemap_clampOr(hdr.a, 0.0, 1.0), 0.0, 1.0);
#ifdef BLOOM
    // Bilinear at this pixel's position in the smaller bloom image (normalized coordinates).
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(uImage, 0));
    vec4 bloom = texture(uBloom, uv) * uBloomFactor;
    ldr = clamp(ldr + tonemap_sanitise(bloom.rgb), 0.0, 1.0);
    alpha = clamp(alpha + max(bloom.a, 0.0), 0.0, 1.0);
#endif
#ifdef GAMMA_CORRECTION
    ldr = pow(ldr, vec3(uInverseGamma));
#endif
    fragColor = vec4(ldr, alpha);
}
