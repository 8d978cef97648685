// Built-in conversion between working spaces (ingest, convert and egress steps of a plan).
#include "colour.glsl"
#include "common/output.glsl"

uniform sampler2D ppfx_Input;
uniform int ppfx_Mode; // 0 copy, 1 sRGB -> linear, 2 linear -> sRGB, 3 copy resampled (nearest)

in vec2 vTexCoord;
out vec4 fragColor;

void main() {
    // texelFetch: conversion steps never resample (their target has the size of their input); only a
    // bypassed pass with a scaled target does (mode 3), taking the nearest texel.
    ivec2 p = ivec2(gl_FragCoord.xy);
    if (ppfx_Mode == 3) {
        ivec2 size = textureSize(ppfx_Input, 0);
        p = clamp(ivec2(floor(vTexCoord * vec2(size))), ivec2(0), size - 1);
    }
    vec4 c = texelFetch(ppfx_Input, p, 0);
    if (ppfx_Mode == 1) {
        c.rgb = ppfx_srgbToLinear(c.rgb);
    } else if (ppfx_Mode == 2) {
        c.rgb = ppfx_linearToSrgb(c.rgb);
    }
    fragColor = ppfx_applyOutputRule(c);
}
