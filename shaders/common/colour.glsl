// The sRGB transfer curves (IEC 61966-2-1), extended to negative values by odd symmetry so out-of-gamut
// (negative) linear values survive a round trip. Same formulas as pp/image/Colour.cpp.
#pragma once

vec3 ppfx_srgbToLinear(vec3 e) {
    vec3 a = abs(e);
    vec3 l = mix(a / 12.92, pow((a + 0.055) / 1.055, vec3(2.4)), greaterThan(a, vec3(0.04045)));
    return sign(e) * l;
}

vec3 ppfx_linearToSrgb(vec3 l) {
    vec3 a = abs(l);
    vec3 e = mix(a * 12.92, 1.055 * pow(a, vec3(1.0 / 2.4)) - 0.055, greaterThan(a, vec3(0.0031308)));
    return sign(l) * e;
}
