#include "common/postprocess.glsl"

uniform sampler2D SourceColor;
uniform sampler2D Lookup;

void main() {
    fragColor = texture(SourceColor, vTexCoord) * texture(Lookup, vTexCoord);
}
