// Sampling for the filter, bloom, tone-map and combine shaders. Positions come from gl_FragCoord and the
// target's size rather than from the interpolated vTexCoord: a pass whose input has its own size then reads
// exactly the texel under each pixel (the interpolated coordinate is ~1e-6 texel off, which the steep curves of
// BrightPass and ToneMap amplify to 1e-3 in float), and magnified or minified reads get their position from one
// product and one division. Filtering is bilinear with float weights and clamp-to-edge addressing, as
// common/sampling.glsl (whose ppfx_bilinearTexels it uses).
#pragma once

#include "common/sampling.glsl"

uniform vec2 TargetDimension;

// This pixel's centre in texels of a texture of the given size (texel i spans [i, i + 1)).
vec2 blur_texelPos(ivec2 size) {
    return gl_FragCoord.xy * vec2(size) / max(TargetDimension, vec2(1.0));
}

// Bilinear at this pixel's centre plus an offset in normalized units of s (TexelKernel), or none.
vec4 blur_sample(sampler2D s, vec2 normalizedOffset) {
    ivec2 size = textureSize(s, 0);
    return ppfx_bilinearTexels(s, blur_texelPos(size) + normalizedOffset * vec2(size), false);
}

vec4 blur_sample(sampler2D s) {
    return ppfx_bilinearTexels(s, blur_texelPos(textureSize(s, 0)), false);
}
