// First level of the log-average luminance reduction (deferred/math/Luminance.h has the scheme and its float
// simulation): each texel covers the 2x2 source block at (2i, 2j), clipped at odd edges, and holds
// (mean log(1e-4 + min(L, 65504)) of its valid pixels, valid count, non-finite count, background count).
// BACKGROUND_MASK (the renderer without an environment): pixels where the GBuffer has no surface (depth 0)
// are empty space, not dark light, and are left out and counted apart.
#include "common/finite.glsl"

uniform sampler2D uImage;
uniform sampler2D uMask; // RT1
uniform vec3 uLuminanceWeights;

out vec4 fragColor;

bool finite(float v) {
    return ppfx_isFinite(v);
}

void main() {
    ivec2 size = textureSize(uImage, 0);
    ivec2 base = ivec2(gl_FragCoord.xy) * 2;
    float sum = 0.0;
    float count = 0.0;
    float nonFinite = 0.0;
    float background = 0.0;
    for (int k = 0; k < 4; ++k) {
        ivec2 p = base + ivec2(k & 1, k >> 1);
        if (p.x >= size.x || p.y >= size.y) {
            continue;
        }
#ifdef BACKGROUND_MASK
        if (!(texelFetch(uMask, p, 0).b > 0.0)) {
            background += 1.0;
            continue;
        }
#endif
        vec3 c = texelFetch(uImage, p, 0).rgb;
        float l = dot(c, uLuminanceWeights);
        if (finite(c.r) && finite(c.g) && finite(c.b) && finite(l)) {
            if (l >= 0.0) {
                sum += log(1e-4 + min(l, 65504.0));
                count += 1.0;
            }
        } else {
            nonFinite += 1.0;
        }
    }
    fragColor = vec4(count > 0.0 ? sum / count : 0.0, count, nonFinite, background);
}
