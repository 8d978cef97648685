#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform vec3 Tint;

void main() {
    fragColor = vec4(texture(SourceColor, vTexCoord).rgb * Tint, 1.0);
}
