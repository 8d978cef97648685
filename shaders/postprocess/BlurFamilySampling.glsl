// Sampling for the filter, bloom, tone-map and combine shaders. Positions come from gl_FragCoord and the
// target's size rather than from the interpolated vTexCoord: a pass whose input has its own size then reads
// exactly the texel under each pixel (the interpolated coordinate is ~1e-6 texel off, which the steep curves of
// BrightPass and ToneMap amplify to 1e-3 in float), and magnified or minified reads get their position from one
// product and one division. Filtering is bilinear with float weights and clamp-to-edge addressing, as
// common/sampling.glsl does.
#pragma once

uniform vec2 TargetDimension;

// This pixel's centre in texels of a texture of the given size (texel i spans [i, i + 1)).
vec2 blur_texelPos(ivec2 size) {
    return gl_FragCoord.xy * vec2(size) / max(TargetDimension, vec2(1.0));
}

// Bilinear at a position in texels.
vec4 blur_bilinearTexels(sampler2D s, vec2 pos) {
    ivec2 size = textureSize(s, 0);
    vec2 t = pos - 0.5;
    vec2 base = floor(t);
    vec2 f = t - base;
    ivec2 i = ivec2(base);
    ivec2 hi = size - 1;
    vec4 p00 = texelFetch(s, clamp(i, ivec2(0), hi), 0);
    vec4 p10 = texelFetch(s, clamp(i + ivec2(1, 0), ivec2(0), hi), 0);
    vec4 p01 = texelFetch(s, clamp(i + ivec2(0, 1), ivec2(0), hi), 0);
    vec4 p11 = texelFetch(s, clamp(i + ivec2(1, 1), ivec2(0), hi), 0);
    vec4 a = mix(p00, p10, f.x);
    vec4 b = mix(p01, p11, f.x);
    return mix(a, b, f.y);
}

// Bilinear at this pixel's centre plus an offset in normalized units of s (TexelKernel), or none.
vec4 blur_sample(sampler2D s, vec2 normalizedOffset) {
    ivec2 size = textureSize(s, 0);
    return blur_bilinearTexels(s, blur_texelPos(size) + normalizedOffset * vec2(size));
}

vec4 blur_sample(sampler2D s) {
    return blur_bilinearTexels(s, blur_texelPos(textureSize(s, 0)));
}
