// Layer: lays LayerMap over the picture, stretched over the whole target (normalized screen coordinates).
// out.rgb = mix(c, l.rgb * Blend.rgb, Blend.a * l.a * EffectWeight). The original looked the layer up at
// pixel coordinates, so it repeated it once per pixel [BUG, fixed]. Its v flip made up for its top-down
// image loader; ppfx uploads textures bottom-up already, so the layer is looked up at vTexCoord as it is and
// shows upright, as in the original. The layer is magnified: filtered with float weights (clamped).
// Alpha kept (the original wrote 1).
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform sampler2D LayerMap;
uniform vec4 Blend;
uniform float EffectWeight;

void main() {
    vec4 c = texture(SourceColor, vTexCoord);
    vec4 l = ppfx_bilinearClamp(LayerMap, vTexCoord);
    fragColor = vec4(ppfx_blend(c.rgb, l.rgb * Blend.rgb, Blend.a * l.a * EffectWeight), c.a);
}
