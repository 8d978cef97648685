// Posterize: each channel, raised to Gamma, is cut down to a multiple of 1/Colors and raised back by 1/Gamma.
// Negative values (float chains) go through the powers by odd symmetry, sign(x) |x|^g, as the sRGB curves do,
// instead of giving NaN. Gamma is taken as at least 1e-3 and Colors as at least 1, so no parameter value
// divides by zero. Where |c|^g * Colors reaches 2^23 the levels are finer than float precision (floor changes
// nothing there) and the power may overflow to Inf (2.5^1e6): the channel is kept as it is, the formula's limit.
// Alpha kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 TargetDimension; // filled by the runtime
uniform float Gamma;
uniform float Colors;
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    float g = max(Gamma, 1e-3);
    float n = max(Colors, 1.0);
    vec3 scaled = pow(abs(c.rgb), vec3(g)) * n;
    vec3 levels = floor(scaled) / n;
    vec3 result = sign(c.rgb) * pow(levels, vec3(1.0 / g));
    result = mix(result, c.rgb, greaterThanEqual(scaled, vec3(8388608.0))); // a select: no Inf * 0
    fragColor = vec4(ppfx_blend(c.rgb, result, EffectWeight), c.a);
}
