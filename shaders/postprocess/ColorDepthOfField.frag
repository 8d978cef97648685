// Depth of field of the forward renderer: SceneColor's alpha a, clamped to [0, 1], is the blur factor (0.5 = in
// focus), the radius r = |10 a - 5| target pixels. For each PoissonTap P: lo = SourceColor (the blurred picture) at
// p + 0.4 r P, hi = SceneColor at p + r P, tap = mix(hi, lo, |2 hi.a - 1|), weight 1 when tap.a >= a else
// |2 tap.a - 1| (alphas clamped to [0, 1]); rgb = mix(centre, sum(w tap.rgb) / sum(w), EffectWeight), alpha kept
// (the blur factor). All lookups bilinear with float weights. Guard: when sum(w) <= 1e-6 (every tap out of focus
// behind a sharp centre) the centre is kept instead of dividing 0 by 0; the sums are accumulated as means.
#include "common/postprocess.glsl"
#include "postprocess/BlurFamilySampling.glsl"

#ifndef TAPS
#define TAPS 8
#endif

uniform sampler2D SourceColor;
uniform sampler2D SceneColor;
uniform vec2 PoissonTap[TAPS];
uniform float EffectWeight;

void main() {
    vec2 target = max(TargetDimension, vec2(1.0));
    vec2 sceneScale = vec2(textureSize(SceneColor, 0)) / target;   // texels per target pixel
    vec2 sourceScale = vec2(textureSize(SourceColor, 0)) / target;
    vec4 centre = ppfx_bilinearTexels(SceneColor, gl_FragCoord.xy * sceneScale, false);
    float factor = clamp(centre.a, 0.0, 1.0);
    float radius = abs(factor * 10.0 - 5.0);
    vec3 sum = vec3(0.0);
    float weights = 0.0;
    for (int i = 0; i < TAPS; ++i) {
        vec2 offset = PoissonTap[i] * radius; // target pixels
        vec4 lo = ppfx_bilinearTexels(SourceColor, (gl_FragCoord.xy + 0.4 * offset) * sourceScale, false);
        vec4 hi = ppfx_bilinearTexels(SceneColor, (gl_FragCoord.xy + offset) * sceneScale, false);
        vec4 tap = mix(hi, lo, abs(2.0 * clamp(hi.a, 0.0, 1.0) - 1.0));
        float ta = clamp(tap.a, 0.0, 1.0);
        float w = (ta >= factor ? 1.0 : abs(2.0 * ta - 1.0)) * (1.0 / float(TAPS)); // a mean: no overflow
        sum += w * tap.rgb;
        weights += w;
    }
    vec3 blurred = weights > 1e-6 / float(TAPS) ? sum / weights : centre.rgb;
    fragColor = vec4(ppfx_blend(centre.rgb, blurred, EffectWeight), centre.a);
}
