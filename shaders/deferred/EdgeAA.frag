// EdgeAA (reference §4.13, GPU Gems 3 ch. 19): edges from the depth and normal discontinuities of the
// 3x3 neighbourhood, then a blur along them by bilinear taps moved w pixels (w = flagged pairs / 4 *
// WeightScale). Variants: MORE_SAMPLES, SHOW_EDGES, SHOW_EDGES_ONLY.
#include "deferred/gbuffer.glsl"

uniform sampler2D uImage; // bilinear, clamp
uniform sampler2D uRT1;
uniform float uWeightScale;
uniform float uMinGradient;

out vec4 fragColor;

// The neighbours in the original's order: TL, T, TR, R, BR, B, BL, L (the four opposing pairs are (i, i+4)).
const ivec2 kOffsets[8] = ivec2[8](ivec2(-1, 1), ivec2(0, 1), ivec2(1, 1), ivec2(1, 0), ivec2(1, -1), ivec2(0, -1),
                                   ivec2(-1, -1), ivec2(-1, 0));

void main() {
    ivec2 size = textureSize(uRT1, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 c0 = texelFetch(uRT1, p, 0);
    float z0 = c0.b;
    vec3 n0 = gbuffer_decodeNormal(c0.rg);
    float z[8];
    float nd[8];
    for (int i = 0; i < 8; ++i) {
        vec4 c = texelFetch(uRT1, clamp(p + kOffsets[i], ivec2(0), size - 1), 0);
        z[i] = c.b;
        nd[i] = dot(gbuffer_decodeNormal(c.rg), n0);
    }
    float edges = 0.0;
    for (int i = 0; i < 4; ++i) {
        float d1 = abs(z[i] - z0);
        float d2 = abs(z0 - z[i + 4]);
        bool depthEdge = max(d1, d2) >= 25.0 * max(min(d1, d2), uMinGradient);
        bool normalEdge = abs(nd[i] - nd[i + 4]) >= 0.4;
        edges += (depthEdge || normalEdge) ? 1.0 : 0.0;
    }
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(uImage, 0));
    vec2 texel = 1.0 / vec2(textureSize(uImage, 0));
    vec4 centre = texture(uImage, uv);
    if (edges == 0.0) {
#ifdef SHOW_EDGES_ONLY
        fragColor = vec4(0.0, 0.0, 0.0, centre.a);
#else
        fragColor = centre;
#endif
        return;
    }
#ifdef SHOW_EDGES_ONLY
    fragColor = vec4(1.0, 1.0, 1.0, centre.a);
#elif defined(SHOW_EDGES)
    fragColor = vec4(1.0, 0.0, 0.0, centre.a);
#else
    float w = edges * 0.25 * uWeightScale;
#ifdef MORE_SAMPLES
    vec4 sum = centre;
    for (int i = 0; i < 8; ++i) {
        sum += texture(uImage, uv + w * vec2(kOffsets[i]) * texel);
    }
    fragColor = sum / 9.0;
#else
    vec4 sum = vec4(0.0);
    for (int i = 1; i < 8; i += 2) { // T, R, B, L
        sum += texture(uImage, uv + w * vec2(kOffsets[i]) * texel);
    }
    fragColor = sum * 0.25;
#endif
#endif
}
