// Posterize: each channel, raised to Gamma, is cut down to a multiple of 1/Colors and raised back by 1/Gamma.
// Negative values (float chains) go through the powers by odd symmetry, sign(x) |x|^g, as the sRGB curves do,
// instead of giving NaN. Gamma is taken as at least 1e-3 and Colors as at least 1, so no parameter value
// divides by zero. Alpha kept.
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
    vec3 levels = floor(pow(abs(c.rgb), vec3(g)) * n) / n;
    vec3 result = sign(c.rgb) * pow(levels, vec3(1.0 / g));
    fragColor = vec4(mix(c.rgb, result, EffectWeight), c.a);
}
