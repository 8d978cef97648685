#include "common/postprocess.glsl"

uniform sampler2D SourceColor;

vec4 shade(vec2 uv);

void main() {
    fragColor = shade(vTexCoord);
}
