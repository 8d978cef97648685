// Softens the picture by Softness.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;

uniform float Softness;

void main() {
    fragColor = texture(SourceColor, vTexCoord) * (1.0 - Softness);
}
