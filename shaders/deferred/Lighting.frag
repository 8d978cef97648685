// Lighting (reference §4.9): Blinn-Phong with the half vector for one light, added onto the image.
// Variants: DIRECTIONAL, POINT or SPOT; SPOT_SMOOTH (outer > inner cone); PROJECTIVE_SPOT, PROJECTIVE_POINT;
// ATTENUATION_LINEAR (the original's 1 - d/range instead of glTF's inverse square); NO_ALBEDO, NO_SPECULAR,
// NO_SPECULAR_COLOR, NO_SPECULAR_EXPONENT; AMBIENT_OCCLUSION; NO_DISCARD.
//
//   out = (saturate(N.L) * albedo + saturate(N.H)^e * specular) * E * attenuation * cone * projected
//
// with E = colour * intensity, and nothing at all where N.L <= 0: a surface facing away from the light gets
// no highlight either (the original added specular there).
#include "deferred/gbuffer.glsl"

uniform sampler2D uRT0;
uniform sampler2D uRT1;
uniform sampler2D uRT2;
uniform sampler2D uProjectiveMap;

uniform vec3 uLightColour;    // colour * intensity, linear
uniform vec3 uLightPosition;  // view space
uniform vec3 uLightDirection; // view space, the direction the light shines (its node's -Z)
uniform float uRange;         // 0 = unlimited
uniform float uCosOuter;
uniform float uCosInner;
uniform mat4 uViewToLight;    // projective spot: view space -> the light's clip space; point: -> light space
uniform bool uOrthographic;

out vec4 fragColor;

const float kPi = 3.14159265358979;

void reject() {
#ifdef NO_DISCARD
    fragColor = vec4(0.0);
#else
    discard;
#endif
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(uRT1, 0));
    vec4 rt1 = texelFetch(uRT1, px, 0);
    float z = rt1.b;
    if (!(z > 0.0)) {
        reject(); // the background has no surface to light
        return;
    }
    vec3 P = gbuffer_viewPosition(uv, z);
    vec3 N = gbuffer_decodeNormal(rt1.rg);
    vec3 V = uOrthographic ? vec3(0.0, 0.0, 1.0) : -normalize(P);

    vec3 E = uLightColour;
#ifdef DIRECTIONAL
    vec3 L = -uLightDirection;
#else
    vec3 Lvec = uLightPosition - P;
    float d = length(Lvec);
    if (uRange > 0.0 && d > uRange) {
        reject();
        return;
    }
    vec3 L = Lvec / max(d, 1e-30);
#ifdef ATTENUATION_LINEAR
    float attenuation = uRange > 0.0 ? clamp(1.0 - d / uRange, 0.0, 1.0) : 1.0;
#else
    // KHR_lights_punctual: inverse square, windowed to reach 0 at the range.
    float attenuation = 1.0 / max(d * d, 1e-8);
    if (uRange > 0.0) {
        float q = d / uRange;
        float w = clamp(1.0 - q * q * q * q, 0.0, 1.0);
        attenuation *= w * w;
    }
#endif
    E *= attenuation;
#endif

#ifdef SPOT
    float cosTheta = dot(-L, uLightDirection);
#ifdef SPOT_SMOOTH
    float cone = smoothstep(uCosOuter, uCosInner, cosTheta);
#else
    float cone = cosTheta >= uCosOuter ? 1.0 : 0.0;
#endif
    if (cone <= 0.0) {
        reject();
        return;
    }
    E *= cone;
#endif

#ifdef PROJECTIVE_SPOT
    vec4 clip = uViewToLight * vec4(P, 1.0);
    if (clip.w <= 0.0) {
        reject();
        return;
    }
    E *= texture(uProjectiveMap, clip.xy / clip.w * 0.5 + 0.5).rgb;
#endif
#ifdef PROJECTIVE_POINT
    // A lat-long image around the light, in the light's own frame.
    vec3 dl = normalize(mat3(uViewToLight) * (-L));
    vec2 llu = vec2(0.5 + atan(dl.x, -dl.z) / (2.0 * kPi), 0.5 + asin(clamp(dl.y, -1.0, 1.0)) / kPi);
    E *= textureLod(uProjectiveMap, llu, 0.0).rgb;
#endif

    float NdotL = dot(N, L);
    if (!(NdotL > 0.0)) {
        reject();
        return;
    }
#if !defined(NO_ALBEDO) || defined(AMBIENT_OCCLUSION)
    vec4 rt0 = texelFetch(uRT0, px, 0);
#endif
#ifdef NO_ALBEDO
    vec3 albedo = vec3(1.0);
#else
    vec3 albedo = rt0.rgb;
#endif
    vec3 c = NdotL * albedo;
#ifndef NO_SPECULAR
    vec4 rt2 = texelFetch(uRT2, px, 0);
#ifdef NO_SPECULAR_COLOR
    vec3 specular = vec3(1.0);
#else
    vec3 specular = rt2.rgb;
#endif
#ifdef NO_SPECULAR_EXPONENT
    float e = 45.0;
#else
    float e = max(rt2.a, 1.17549435e-38);
#endif
    vec3 H = L + V;
    float hl = length(H);
    H = hl > 0.0 ? H / hl : N; // light straight from behind the eye: the half vector is undefined
    float NdotH = clamp(dot(N, H), 0.0, 1.0);
    c += pow(NdotH, e) * specular;
#endif
    c *= E;
#ifdef AMBIENT_OCCLUSION
    c *= clamp(rt0.a, 0.0, 1.0);
#endif
    fragColor = vec4(c, 1.0);
}
