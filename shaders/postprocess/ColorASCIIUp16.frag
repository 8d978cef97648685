// ASCII, second pass: every 16x16 cell of the target becomes one glyph, coloured by the cell's mean colour
// (SourceColor, the 1/16-size output of ColorDownFilter16: texel (x/16, y/16)). The glyph is chosen by the
// cell's luminance lum = dot(rgb, (0.3, 0.59, 0.11)): slice floor(256 lum), clamped to 0..255, of the ASCII
// atlas (256 slices of 16x16 texels side by side, sparse to dense). out = mix(SceneColor, glyph * 1.5 *
// normalize(cell), EffectWeight). The original normalized black cells to NaN [BUG, fixed]: a cell shorter
// than 1e-6 uses the grey direction. Alpha: SceneColor's, kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform sampler2D SceneColor;
uniform sampler2D ASCII;
uniform vec2 TargetDimension;
uniform float EffectWeight;

void main() {
    ivec2 pixel = ivec2(floor(vTexCoord * TargetDimension));
    ivec2 cells = textureSize(SourceColor, 0);
    vec3 cell = texelFetch(SourceColor, clamp(pixel / 16, ivec2(0), cells - 1), 0).rgb;
    float lum = dot(cell, vec3(0.3, 0.59, 0.11));
    int slice = int(clamp(floor(256.0 * lum), 0.0, 255.0));
    float glyph = texelFetch(ASCII, ivec2(16 * slice, 0) + pixel % 16, 0).r;
    float len = length(cell);
    vec3 direction = len > 1e-6 ? cell / len : vec3(0.57735027);
    vec4 scene = ppfx_bilinearClamp(SceneColor, vTexCoord);
    fragColor = vec4(ppfx_blend(scene.rgb, glyph * 1.5 * direction, EffectWeight), scene.a);
}
