// Up filter (UpFilter4; Up4 with NEAREST): mix(SceneColor, SourceColor, EffectWeight), all four channels, both
// read at this pixel's normalized position, so a small SourceColor is magnified over the whole target. Bilinear
// with float weights (hardware 8-bit filtering is up to 1.7 LSB off at this magnification); NEAREST picks the
// texel under the pixel centre with integer arithmetic (texel floor((x + 0.5) * size / target)), so no
// rounding of the interpolated coordinate can move a block edge.
#include "common/postprocess.glsl"
#include "postprocess/BlurFamilySampling.glsl"

uniform sampler2D SourceColor;
uniform sampler2D SceneColor;
uniform float EffectWeight;

#ifdef NEAREST
vec4 nearestTexel(sampler2D s) {
    ivec2 size = textureSize(s, 0);
    ivec2 target = max(ivec2(TargetDimension + 0.5), ivec2(1));
    ivec2 p = ivec2(gl_FragCoord.xy);
    return texelFetch(s, min(((2 * p + 1) * size) / (2 * target), size - 1), 0);
}
#endif

void main() {
#ifdef NEAREST
    vec4 source = nearestTexel(SourceColor);
    vec4 scene = nearestTexel(SceneColor);
#else
    vec4 source = blur_sample(SourceColor);
    vec4 scene = blur_sample(SceneColor);
#endif
    fragColor = ppfx_blend(scene, source, EffectWeight);
}
