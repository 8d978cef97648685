// Bleach bypass: the colour is blended with itself in "overlay" fashion (multiply below a luminance of about
// 0.45, screen above, with a 0.1 wide soft switch), by Opacity times the pixel's alpha. Alpha kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform vec2 TargetDimension; // filled by the runtime
uniform float Opacity;
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    float lum = dot(vec3(0.25, 0.65, 0.1), c.rgb);
    float blend = clamp(10.0 * (lum - 0.45), 0.0, 1.0);
    vec3 multiplied = 2.0 * c.rgb * lum;
    vec3 screened = 1.0 - 2.0 * (1.0 - lum) * (1.0 - c.rgb);
    vec3 bleached = mix(multiplied, screened, blend);
    float amount = Opacity * c.a;
    vec3 result = amount * bleached + (1.0 - amount) * c.rgb;
    fragColor = vec4(ppfx_blend(c.rgb, result, EffectWeight), c.a);
}
