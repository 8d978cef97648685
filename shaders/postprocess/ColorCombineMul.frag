// Multiplicative combine: rgb = mix(SceneColor, SceneColor * SourceColor, EffectWeight) (float-weight bilinear,
// as a scaled pass may magnify SourceColor). Alpha is the scene's. Products beyond the float range saturate at
// +-3e38.
#include "common/postprocess.glsl"
#include "postprocess/BlurFamilySampling.glsl"

uniform sampler2D SourceColor;
uniform sampler2D SceneColor;
uniform float EffectWeight;

void main() {
    vec4 scene = blur_sample(SceneColor);
    vec4 s = blur_sample(SourceColor);
    vec3 product = clamp(scene.rgb * s.rgb, -3.0e38, 3.0e38);
    fragColor = vec4(clamp(mix(scene.rgb, product, EffectWeight), -3.0e38, 3.0e38), scene.a);
}
