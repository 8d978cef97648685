// Additive combine (Combine4, Combine8): rgb = SceneColor + EffectWeight * SourceColor, the small SourceColor
// (a glow or bloom) magnified bilinearly with float weights. Alpha is the scene's: the glow adds light, not
// coverage. Sums beyond the float range saturate at +-3e38; NaN stays NaN.
#include "common/postprocess.glsl"
#include "common/finite.glsl"
#include "postprocess/BlurFamilySampling.glsl"

uniform sampler2D SourceColor;
uniform sampler2D SceneColor;
uniform float EffectWeight;

void main() {
    vec4 scene = blur_sample(SceneColor);
    vec4 glow = blur_sample(SourceColor);
    fragColor = vec4(ppfx_saturateKeepNan(scene.rgb + EffectWeight * glow.rgb, 3.0e38), scene.a);
}
