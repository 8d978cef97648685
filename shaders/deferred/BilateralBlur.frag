// One direction of the cross-bilateral blur of the AO passes (reference §4.4): a Gaussian over
// r = -R..R full-size texels along uDirection, each tap weighted down by its depth difference to the centre
// so AO does not bleed across depth edges: w(r) = exp(-r^2 falloff - (z_r - z_0)^2 sharpness).
//
// Every tap steps one full-size texel for both the depth and the AO: the AO input is sampled at the
// normalized centre of the same texel, bilinearly from the reduced AO target in the first pass and exactly
// (a texel centre) from the full-size intermediate in the second. (The original stepped one input texel
// for the AO, i.e. two full-size texels on a half-size input, against one for the depth.)
// Taps off screen or on the background are left out; the centre tap has weight exactly 1, so the sum of
// the weights is at least 1 and the division is safe. The background itself gets AO 1.
#include "deferred/ao.glsl"

uniform sampler2D uAO;  // red channel, linear filtering, clamp to edge
uniform sampler2D uRT1; // linear depth in b
uniform ivec2 uDirection;
uniform int uRadius;      // floor(BlurRadius)
uniform float uFalloff;   // 1 / (2 sigma^2), sigma = (BlurRadius + 1) / 2
uniform float uSharpness; // (BlurSharpness / SceneScale)^2, at most 1e30

out vec4 fragColor;

void main() {
    ivec2 size = textureSize(uRT1, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    float z0 = texelFetch(uRT1, p, 0).b;
    float ao = 1.0;
    if (ao_surface(z0)) {
        float sum = 0.0;
        float weights = 0.0;
        for (int r = -uRadius; r <= uRadius; ++r) {
            ivec2 q = p + r * uDirection;
            if (!ao_onScreen(q, size)) {
                continue;
            }
            float z = texelFetch(uRT1, q, 0).b;
            if (!ao_surface(z)) {
                continue;
            }
            // Clamped so the square stays finite: 0 * Inf would make a NaN weight when sharpness is 0.
            float dz = clamp(z - z0, -1.0e15, 1.0e15);
            float w = exp(-float(r * r) * uFalloff - dz * dz * uSharpness);
            sum += w * ao_saturate(texture(uAO, (vec2(q) + 0.5) / vec2(size)).r);
            weights += w;
        }
        ao = weights > 0.0 ? sum / weights : 1.0;
    }
    fragColor = vec4(ao_saturate(ao)); // R8 intermediate (red) or RT0 (colour mask alpha only)
}
