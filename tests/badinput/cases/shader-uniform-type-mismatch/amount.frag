#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform float Amount;

void main() {
    fragColor = texture(SourceColor, vTexCoord) * Amount;
}
