// Tiles: the picture is cut into square tiles of TargetDimension.x / Tiles pixels (Tiles across the width,
// from the lower-left corner; the top row may be partial), each filled with the colour at its centre and
// bevelled: inside the tile's lower-right triangle (s.x > s.y, s = position in the tile, 0..1) the bottom
// band of EdgeWidth is lightened by 1 - EdgeColor and the right band darkened by it. Alpha kept. The centre
// lies between texels: it is filtered in the shader (common/sampling.glsl) to hold 1 LSB.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform float Tiles;
uniform float EdgeWidth;
uniform vec3 EdgeColor;
uniform vec2 TargetDimension;
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    vec2 dim = max(TargetDimension, vec2(1.0));
    float size = dim.x / max(Tiles, 1e-3); // tile side in pixels
    vec2 p = gl_FragCoord.xy;              // = vTexCoord * TargetDimension, exact at pixel centres
    vec2 base = floor(p / size) * size;
    vec2 s = (p - base) / size;
    vec3 centre = ppfx_bilinearClamp(SourceColor, (base + 0.5 * size) / dim).rgb;
    vec3 bevel = 1.0 - EdgeColor;
    bool lowerRight = s.x > s.y;
    bool high = s.x > 1.0 - EdgeWidth || s.y > 1.0 - EdgeWidth;
    bool low = s.x < EdgeWidth || s.y < EdgeWidth;
    vec3 result = centre + (lowerRight && low ? bevel : vec3(0.0)) - (lowerRight && high ? bevel : vec3(0.0));
    fragColor = vec4(ppfx_blend(c.rgb, result, EffectWeight), c.a);
}
