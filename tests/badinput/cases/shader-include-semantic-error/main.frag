#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
#include "lib.glsl"

void main() {
    fragColor = texture(SourceColor, vTexCoord) * gain();
}
