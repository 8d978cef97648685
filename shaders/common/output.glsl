// The output rule: what the runtime does to every value a step writes, before the target stores it
// (docs/formats.md, "The output rule"). The plan decides the rule per step from the target's format; the
// uniforms carry it, so passes that share a program may write targets of different formats.
//  - Float targets: each channel is clamped to the target's largest finite magnitude (65504 for half,
//    FLT_MAX for float), so a value that would overflow is stored as the largest finite value instead of
//    +-Inf. NaN is kept: it is reported (ppfx explain --check-finite), not hidden.
//  - 8-bit targets: an offset of at most +-0.48 of one 8-bit step, the same for the four channels of a
//    pixel, is added before the target rounds (rectangular dither). Smooth gradients then average to their
//    true value instead of banding, and the stored value stays within one step of the exact one
//    (0.5 + 0.48 < 1). The offset comes from a hash of the pixel and the step, so runs are reproducible
//    and consecutive 8-bit steps use uncorrelated patterns. image/Dither.cpp computes the same offsets.
#pragma once

#include "common/finite.glsl"

uniform float ppfx_OutputLimit;     // > 0: clamp to [-limit, limit]; 0: no clamp
uniform float ppfx_DitherAmplitude; // peak-to-peak offset in 8-bit steps (0.96); 0: no dither
uniform uint ppfx_DitherSalt;       // the step's index

// A 32-bit integer hash with good avalanche (the "lowbias32" constants).
uint ppfx_hash32(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// Uniform in [-0.5, 0.5), from the top 24 bits of the hash (exact in float).
float ppfx_ditherOffset(uvec2 pixel, uint salt) {
    uint h = ppfx_hash32(pixel.x ^ ppfx_hash32(pixel.y ^ ppfx_hash32(salt)));
    return float(h >> 8u) * (1.0 / 16777216.0) - 0.5;
}

// The rule with explicit values: the last stage of a fused program uses the uniforms above, its intermediate
// stages their own (shader/PassFusion.h).
vec4 ppfx_outputRule(vec4 c, float limit, float ditherAmplitude, uint salt) {
    if (limit > 0.0) {
        c = ppfx_saturateKeepNan(c, limit);
    }
    if (ditherAmplitude > 0.0) {
        c += vec4(ppfx_ditherOffset(uvec2(gl_FragCoord.xy), salt) * ditherAmplitude / 255.0);
    }
    return c;
}

vec4 ppfx_applyOutputRule(vec4 c) {
    return ppfx_outputRule(c, ppfx_OutputLimit, ppfx_DitherAmplitude, ppfx_DitherSalt);
}

// What a render target stores of a value the output rule has been applied to, for the intermediate stages of
// a fused program (which never reach a target): 0 RGBA32F (kept), 1 RGBA16F (rounded to half), 2 RGBA8
// (clamped to [0, 1], rounded to 1/255), 3 RGBA8 of an R8G8B8 chain (the same, alpha 1: those targets mask
// alpha writes and keep the 1 they were cleared to).
vec4 ppfx_storeAs(vec4 c, int kind) {
    if (kind == 1) {
        return vec4(unpackHalf2x16(packHalf2x16(c.xy)), unpackHalf2x16(packHalf2x16(c.zw)));
    }
    if (kind >= 2) {
        vec4 q = floor(clamp(c, 0.0, 1.0) * 255.0 + 0.5) / 255.0;
        return kind == 3 ? vec4(q.rgb, 1.0) : q;
    }
    return c;
}
