// Down4 (the original's PassThrough with nearest filtering): the SourceColor texel under this pixel's centre,
// texel floor((x + 0.5) * size / target) computed with integers, so a down-scale by 4 of a multiple-of-4 size picks
// texel 4i + 2 of every block. All four channels.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform vec2 TargetDimension;

void main() {
    ivec2 size = textureSize(SourceColor, 0);
    ivec2 target = max(ivec2(TargetDimension + 0.5), ivec2(1));
    ivec2 p = ivec2(gl_FragCoord.xy);
    fragColor = texelFetch(SourceColor, min(((2 * p + 1) * size) / (2 * target), size - 1), 0);
}
