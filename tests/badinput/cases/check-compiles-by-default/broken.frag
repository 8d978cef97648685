#include "common/postprocess.glsl"

uniform sampler2D SourceColor;

void main() {
    fragColor = texture(SourceColor, vTexCoord) + ;
}
