// Downscale by an exact box filter: each output texel is the mean of the source texels whose centres fall in
// its footprint (at least one), so no source pixel is skipped whatever the factor (the original took 16
// bilinear taps, which at 8x covers a quarter of each block). BLOOM: then tone map (TONE_MAPPING) and the
// bright pass max(0, c - threshold), on all four channels as the original.
#ifdef BLOOM
#include "deferred/tonemap.glsl"
uniform float BloomBrightThreshold;
#endif

uniform sampler2D uSource;
uniform vec2 uOutputSize;

out vec4 fragColor;

void main() {
    ivec2 src = textureSize(uSource, 0);
    ivec2 o = ivec2(gl_FragCoord.xy);
    ivec2 outSize = ivec2(uOutputSize);
    // Footprint [o * src / out, (o + 1) * src / out) in integer texels, never empty.
    ivec2 lo = (o * src) / outSize;
    ivec2 hi = max(((o + 1) * src) / outSize, lo + 1);
    vec4 sum = vec4(0.0);
    for (int y = lo.y; y < hi.y; ++y) {
        for (int x = lo.x; x < hi.x; ++x) {
            sum += texelFetch(uSource, ivec2(x, y), 0);
        }
    }
    vec4 c = sum / float((hi.x - lo.x) * (hi.y - lo.y));
#ifdef BLOOM
#ifdef TONE_MAPPING
    c.rgb = tonemap(c.rgb);
    c.a = clamp(c.a, 0.0, 1.0);
#endif
    c = max(vec4(0.0), c - vec4(BloomBrightThreshold));
#endif
    fragColor = c;
}
