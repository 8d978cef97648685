// NaN and Inf tests by the bits. Comparisons cannot be trusted for this: GLSL compilers may assume there are
// no NaNs and rewrite x != x as false or !(a <= b) as a > b (Mesa does), so every guard that must see NaN
// (the deferred shaders', the runtime's output rule in output.glsl) uses these.
#pragma once

bool ppfx_isNan(float v) {
    uint b = floatBitsToUint(v);
    return (b & 0x7f800000u) == 0x7f800000u && (b & 0x007fffffu) != 0u;
}

bool ppfx_isFinite(float v) {
    return (floatBitsToUint(v) & 0x7f800000u) != 0x7f800000u;
}

// Each channel clamped to [-limit, limit], NaN kept (clamp alone passes NaN through or not, by the driver's
// whim: Mesa turns it into -limit, which would hide it from ppfx explain --check-finite).
vec4 ppfx_saturateKeepNan(vec4 v, float limit) {
    for (int i = 0; i < 4; ++i) {
        if (!ppfx_isNan(v[i])) {
            v[i] = clamp(v[i], -limit, limit);
        }
    }
    return v;
}

vec3 ppfx_saturateKeepNan(vec3 v, float limit) {
    return ppfx_saturateKeepNan(vec4(v, 0.0), limit).rgb;
}

// NaN -> lo, otherwise clamped to [lo, hi] (clamp alone passes NaN through or not, by the driver's whim).
float ppfx_clampOr(float v, float lo, float hi) {
    return ppfx_isNan(v) ? lo : clamp(v, lo, hi);
}
