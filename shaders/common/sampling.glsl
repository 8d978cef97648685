// Bilinear filtering done in the shader with float weights. Hardware filtering of 8-bit textures uses 8-bit
// fractional weights (NVIDIA, AMD, and llvmpipe's fast unorm8 path alike), which costs up to ~1.7 LSB at strong
// magnification; effects whose reference must hold to 1 LSB at any size sample through these instead.
// Addressing is explicit: the sampler's wrap state does not apply.
#pragma once

vec4 ppfx_fetch(sampler2D s, ivec2 p, ivec2 size, bool repeat) {
    ivec2 q = repeat ? ((p % size) + size) % size : clamp(p, ivec2(0), size - 1);
    return texelFetch(s, q, 0);
}

// Bilinear at a position in texels of s (texel i spans [i, i + 1), so its centre is i + 0.5).
vec4 ppfx_bilinearTexels(sampler2D s, vec2 pos, bool repeat) {
    ivec2 size = textureSize(s, 0);
    vec2 t = pos - 0.5;
    vec2 f = fract(t);
    ivec2 i = ivec2(floor(t));
    vec4 a = mix(ppfx_fetch(s, i, size, repeat), ppfx_fetch(s, i + ivec2(1, 0), size, repeat), f.x);
    vec4 b = mix(ppfx_fetch(s, i + ivec2(0, 1), size, repeat), ppfx_fetch(s, i + ivec2(1, 1), size, repeat), f.x);
    return mix(a, b, f.y);
}

// Bilinear at normalized coordinates.
vec4 ppfx_bilinear(sampler2D s, vec2 uv, bool repeat) { return ppfx_bilinearTexels(s, uv * vec2(textureSize(s, 0)), repeat); }

vec4 ppfx_bilinearClamp(sampler2D s, vec2 uv) { return ppfx_bilinear(s, uv, false); }
vec4 ppfx_bilinearRepeat(sampler2D s, vec2 uv) { return ppfx_bilinear(s, uv, true); }

// This pixel of s. When s has the target's size (a pass without a scale), the pixel centre is a texel centre:
// fetch it exactly instead of filtering at the interpolated uv, whose float32 rounding mixes in about 1e-6 of the
// neighbours, which steep formulas (Bleach, Squisher, thresholds) amplify.
vec4 ppfx_texelAtPixel(sampler2D s, vec2 uv, vec2 targetSize) {
    if (textureSize(s, 0) == ivec2(targetSize)) {
        return texelFetch(s, ivec2(gl_FragCoord.xy), 0);
    }
    return texture(s, uv);
}
