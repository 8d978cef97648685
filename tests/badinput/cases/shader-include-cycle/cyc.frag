#include "common/postprocess.glsl"
#include "a.glsl"

void main() { fragColor = vec4(1.0); }
