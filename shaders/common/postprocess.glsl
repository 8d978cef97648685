// The inputs every post-process fragment shader may use (docs/formats.md, "Shader contract"). Include it, or
// declare the same names yourself: the runtime binds by name.
#pragma once

in vec2 vTexCoord;    // normalized position in the target, (0,0) = lower-left
in vec2 vSourcePixel; // the same position in SourceColor pixels
in vec2 vScenePixel;  // the same position in SceneColor pixels

out vec4 fragColor;

// The EffectWeight blend, a (1 - w) + b w. Not mix(): drivers evaluate mix as a + w (b - a), which at w = 1 is b
// only up to the rounding of (b - a) + a, a loss of all of b's digits where a is much larger (an HDR 3482
// clipped to 0.9 kept 1.2e-4 of error). This form is exactly a at w = 0 and exactly b at w = 1.
vec3 ppfx_blend(vec3 a, vec3 b, float w) {
    return a * (1.0 - w) + b * w;
}

vec4 ppfx_blend(vec4 a, vec4 b, float w) {
    return a * (1.0 - w) + b * w;
}
