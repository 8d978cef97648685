#include "common/postprocess.glsl"
#include "d.glsl"

void main() { fragColor = vec4(1.0); }
