#include "common/postprocess.glsl"
#include nowhere.glsl

void main() { fragColor = vec4(1.0); }
