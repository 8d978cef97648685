// Multiplicative combine: rgb = mix(SceneColor, SceneColor * SourceColor, EffectWeight) (float-weight bilinear,
// as a scaled pass may magnify SourceColor). Alpha is the scene's. Products beyond the float range saturate at
// +-3e38; NaN stays NaN.
#include "common/postprocess.glsl"
#include "common/finite.glsl"
#include "postprocess/BlurFamilySampling.glsl"

uniform sampler2D SourceColor;
uniform sampler2D SceneColor;
uniform float EffectWeight;

void main() {
    vec4 scene = blur_sample(SceneColor);
    vec4 s = blur_sample(SourceColor);
    vec3 product = ppfx_saturateKeepNan(scene.rgb * s.rgb, 3.0e38);
    fragColor = vec4(ppfx_saturateKeepNan(ppfx_blend(scene.rgb, product, EffectWeight), 3.0e38), scene.a);
}
