// Black and white: a hard threshold on luminance. Pixels whose dot(rgb, LuminanceConvert) is above
// MiddleIntensity become white, the others black. The default weights (0.299, 0.587, 0.184) are the
// original's (0.184 is a typo of 0.114, kept: it is the effect's look). Alpha kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 TargetDimension; // filled by the runtime
uniform vec3 LuminanceConvert;
uniform float MiddleIntensity;
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    float i = dot(c.rgb, LuminanceConvert);
    vec3 target = i > MiddleIntensity ? vec3(1.0) : vec3(0.0);
    fragColor = vec4(c.rgb * (1.0 - EffectWeight) + target * EffectWeight, c.a); // exact at EffectWeight 1
}
