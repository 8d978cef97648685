// Built-in conversion between working spaces (ingest, convert and egress steps of a plan).
#include "colour.glsl"

uniform sampler2D ppfx_Input;
uniform int ppfx_Mode; // 0 copy, 1 sRGB -> linear, 2 linear -> sRGB

in vec2 vTexCoord;
out vec4 fragColor;

void main() {
    // texelFetch: conversion steps never resample (their target has the size of their input).
    vec4 c = texelFetch(ppfx_Input, ivec2(gl_FragCoord.xy), 0);
    if (ppfx_Mode == 1) {
        c.rgb = ppfx_srgbToLinear(c.rgb);
    } else if (ppfx_Mode == 2) {
        c.rgb = ppfx_linearToSrgb(c.rgb);
    }
    fragColor = c;
}
