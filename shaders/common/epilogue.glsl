// Appended by the runtime to every pass's fragment shader, whose own main it renamed ppfx_pass_main (a
// #define in the shader's head, undone before this file). PPFX_OUTPUT is the shader's one vec4 output.
#include "common/output.glsl"

void main() {
    ppfx_pass_main();
    PPFX_OUTPUT = ppfx_applyOutputRule(PPFX_OUTPUT);
}
