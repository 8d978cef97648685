// Reading the GBuffer (deferred/renderer/GBufferLayout.h): the normal decoding, the view-space position from
// linear depth, and the finiteness test. The decoding mirrors deferred/math/NormalEncoding.h operation for
// operation (its tests bound the error of this exact arithmetic).
#pragma once

#include "common/finite.glsl"

// P = ((2 uv - 1) * (ppfx_RayScale * z + ppfx_RayOffset), -z): perspective and orthographic cameras alike
// (deferred/gpu/CameraState.h).
uniform vec2 ppfx_RayScale;
uniform vec2 ppfx_RayOffset;

vec3 gbuffer_viewPosition(vec2 uv, float z) {
    return vec3((uv * 2.0 - 1.0) * (ppfx_RayScale * z + ppfx_RayOffset), -z);
}

// Every input decodes to a unit vector: the cleared background (0,0) and points outside the disc land on
// its rim (n.z = -1); NaN gives (0,0,1).
vec3 gbuffer_decodeNormal(vec2 enc) {
    if (ppfx_isNan(enc.x) || ppfx_isNan(enc.y)) {
        return vec3(0.0, 0.0, 1.0);
    }
    vec2 f2 = clamp(enc, 0.0, 1.0) * 4.0 - 2.0;
    float f = dot(f2, f2);
    if (f > 4.0) {
        f2 *= 2.0 / sqrt(f);
        f = 4.0;
    }
    float g = sqrt(max(1.0 - f * 0.25, 0.0));
    return vec3(f2 * g, 1.0 - f * 0.5);
}

vec2 gbuffer_encodeNormal(vec3 n) {
    if (n.z >= 0.0) {
        return n.xy / sqrt(8.0 * n.z + 8.0) + 0.5;
    }
    float s = length(n.xy);
    float r = sqrt((1.0 - n.z) * 0.125);
    return (s > 0.0 ? n.xy * (r / s) : vec2(r, 0.0)) + 0.5;
}
