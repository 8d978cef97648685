// What the screen-space AO passes (HBAO.frag, HDAO.frag, BilateralBlur.frag) share. They read the GBuffer
// texel by texel at its full resolution, whatever the size of the target they render, so positions and
// depths always come from the same texel (no sampling disparity between xy and z).
#pragma once

#include "deferred/gbuffer.glsl"

// A depth that belongs to a surface: the cleared background (0), negative, NaN and Inf do not. NaN fails
// both comparisons, so no isnan is needed.
bool ao_surface(float z) {
    return z > 0.0 && z < 1.0e30;
}

bool ao_onScreen(ivec2 t, ivec2 size) {
    return all(greaterThanEqual(t, ivec2(0))) && all(lessThan(t, size));
}

// The GBuffer texel under the centre of this fragment of a target of targetSize (reduced or full size).
ivec2 ao_centreTexel(vec2 fragCoord, vec2 targetSize, ivec2 gbufferSize) {
    ivec2 t = ivec2(floor(fragCoord / targetSize * vec2(gbufferSize)));
    return clamp(t, ivec2(0), gbufferSize - 1);
}

// [0,1] for every input; NaN (which no guarded path produces) becomes 1, "no occlusion".
float ao_saturate(float x) {
    return x >= 0.0 ? min(x, 1.0) : (x < 0.0 ? 0.0 : 1.0);
}
