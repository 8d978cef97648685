// EndHDR's final pass (reference §4.16 E): Reinhard tone mapping with the adapted log-average, the bloom
// added, the display gamma. Variants: TONE_MAPPING, BLOOM, GAMMA_CORRECTION, ORIGINAL_COLOUR_SCALING. Also
// the fragment shader of the library's EndHDR effect (materials/PostProcess/ColorEndHDR.mat), whose class
// measures the luminance and renders the bloom (deferred/effects/EndHdrEffect.cpp); there the output file's
// encoding replaces GAMMA_CORRECTION.
#include "deferred/tonemap.glsl"

uniform sampler2D SourceColor;
uniform sampler2D Bloom;
uniform float BloomFactor;
uniform float Gamma;

out vec4 fragColor;

void main() {
    vec4 hdr = texelFetch(SourceColor, ivec2(gl_FragCoord.xy), 0);
#ifdef TONE_MAPPING
    vec3 ldr = tonemap(hdr.rgb);
#else
    vec3 ldr = clamp(tonemap_sanitise(hdr.rgb), 0.0, 1.0);
#endif
    float alpha = clamp(tonemap_clampOr(hdr.a, 0.0, 1.0), 0.0, 1.0);
#ifdef BLOOM
    // Bilinear at this pixel's position in the smaller bloom image (normalized coordinates).
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(SourceColor, 0));
    vec4 bloom = texture(Bloom, uv) * BloomFactor;
    ldr = clamp(ldr + tonemap_sanitise(bloom.rgb), 0.0, 1.0);
    alpha = clamp(alpha + max(bloom.a, 0.0), 0.0, 1.0);
#endif
#ifdef GAMMA_CORRECTION
    // NaN or <= 0 is no display gamma: no correction (deferred/math/ToneMapping.h).
    float inverse = (ppfx_isNan(Gamma) || Gamma <= 0.0) ? 1.0 : 1.0 / Gamma;
    ldr = pow(ldr, vec3(inverse));
#endif
    fragColor = vec4(ldr, alpha);
}
