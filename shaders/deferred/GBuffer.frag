// The GBuffer über-shader (layout: deferred/renderer/GBufferLayout.h; variants: GBufferVariant.cpp). One
// #define per material feature; a variant without a feature contains none of its code.
#include "deferred/gbuffer.glsl"

in vec3 vViewPosition;
in vec3 vNormal;
in vec2 vUv;
in vec3 vTangent;
in vec3 vBitangent;

layout(location = 0) out vec4 outRT0; // albedo, AO
layout(location = 1) out vec4 outRT1; // normal encoding, linear view depth, 1
layout(location = 2) out vec4 outRT2; // specular colour, exponent
layout(location = 3) out vec4 outRT3; // self-illumination, glow

uniform vec4 uBaseColour; // linear RGBA
uniform float uMetallic;
uniform float uRoughness;
uniform vec3 uEmissive;
uniform float uAlphaCutoff;
uniform float uGlow;
uniform float uParallaxScale;
uniform float uNormalMapScale;
uniform float uOcclusionStrength;
uniform float uIndexOfRefraction;
uniform float uFresnelPower;
uniform mat4 uInverseView;

uniform sampler2D uDiffuseMap;           // sRGB view: linear when sampled
uniform sampler2D uMetallicRoughnessMap; // B metallic, G roughness
uniform sampler2D uNormalMap;
uniform sampler2D uHeightMap;
uniform sampler2D uOcclusionMap;
uniform sampler2D uEmissiveMap;          // sRGB view
uniform sampler2D uLightMap;             // sRGB view
uniform sampler2D uGlowMap;
uniform sampler2D uReflectionMap;        // sphere map, sRGB view
uniform samplerCube uEnvironmentCube;    // the scene's environment, linear

const float kPi = 3.14159265358979;

// Blinn-Phong exponent from glTF roughness (deferred/scene/PbrMapping.h): a Beckmann-like lobe of the same
// width, 2 / r^4 - 2, clamped to [1, 2048] (r = 0 would be an infinitely sharp highlight).
float specularExponent(float roughness) {
    float r = clamp(roughness, 0.0, 1.0);
    float r4 = r * r * r * r;
    return r4 <= 2.0 / 2050.0 ? 2048.0 : clamp(2.0 / r4 - 2.0, 1.0, 2048.0);
}

void main() {
    vec2 uv = vUv;
    vec3 n = normalize(vNormal);
#if defined(NORMAL_MAP) || defined(PARALLAX)
    vec3 t = normalize(vTangent - n * dot(n, vTangent));
    vec3 b = vBitangent;
#endif
#ifdef PARALLAX
    // Parallax with offset limiting (no division by e.z), refined once, the original's scheme; the bias is
    // half the scale (the original's fixed -0.02 at its default 0.04).
    vec3 v = -vViewPosition;
    vec3 e = normalize(vec3(dot(v, t), dot(v, b), dot(v, n)));
    float h = texture(uHeightMap, uv).r;
    vec2 uv1 = uv + (h * uParallaxScale - 0.5 * uParallaxScale) * e.xy;
    float h2 = 0.5 * (h + texture(uHeightMap, uv1).r);
    uv = uv + (h2 * uParallaxScale - 0.5 * uParallaxScale) * e.xy;
#endif

    vec4 base = uBaseColour;
#ifdef DIFFUSE_MAP
    base *= texture(uDiffuseMap, uv);
#endif
#ifdef ALPHA_TEST
    if (base.a < uAlphaCutoff) {
        discard;
    }
#endif
#ifdef ALPHA_DITHER
    // Screen-door transparency: a GBuffer holds one surface per pixel, so BLEND keeps a fraction alpha of
    // the pixels in a 4x4 ordered pattern.
    ivec2 q = ivec2(gl_FragCoord.xy) & 3;
    const float bayer[16] = float[16](0.0, 8.0, 2.0, 10.0, 12.0, 4.0, 14.0, 6.0, 3.0, 11.0, 1.0, 9.0, 15.0,
                                      7.0, 13.0, 5.0);
    if (base.a <= (bayer[q.y * 4 + q.x] + 0.5) / 16.0) {
        discard;
    }
#endif

    float metallic = clamp(uMetallic, 0.0, 1.0);
    float roughness = uRoughness;
#ifdef METALLIC_ROUGHNESS_MAP
    vec4 mr = texture(uMetallicRoughnessMap, uv);
    metallic *= mr.b;
    roughness *= mr.g;
#endif
    vec3 albedo = base.rgb * (1.0 - metallic);

#ifdef NORMAL_MAP
    vec3 tn = texture(uNormalMap, uv).xyz * 2.0 - 1.0;
    tn.xy *= uNormalMapScale;
    n = normalize(tn.x * t + tn.y * b + tn.z * n);
#endif
    if (ppfx_isNan(n.x) || ppfx_isNan(n.y) || ppfx_isNan(n.z)) {
        n = vec3(0.0, 0.0, 1.0); // a degenerate normal must not put NaN into the GBuffer
    }

#if defined(SPHERE_REFLECTION_MAP) || defined(CUBE_REFLECTION_MAP)
    vec3 r = mat3(uInverseView) * reflect(normalize(vViewPosition), n);
#ifdef SPHERE_REFLECTION_MAP
    float m = max(2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)), 1.17549435e-38);
    vec3 reflection = texture(uReflectionMap, vec2(r.x / m + 0.5, 1.0 - (r.y / m + 0.5))).rgb;
#else
    vec3 reflection = texture(uEnvironmentCube, r).rgb;
#endif
    float reflectivity = 1.0;
#ifdef FRESNEL_REFLECTION
    float eta = 1.0 / uIndexOfRefraction;
    float r0 = clamp(((1.0 - eta) / (1.0 + eta)) * ((1.0 - eta) / (1.0 + eta)), 0.0, 1.0);
    float c = clamp(1.0 - dot(normalize(-vViewPosition), n), 0.0, 1.0);
    reflectivity = r0 + (1.0 - r0) * pow(c, max(uFresnelPower, 1.17549435e-38));
#endif
    albedo = mix(albedo, reflection, reflectivity);
#endif

    float ao = 1.0;
#ifdef OCCLUSION_MAP
    ao = 1.0 + uOcclusionStrength * (texture(uOcclusionMap, uv).r - 1.0);
#endif
    outRT0 = vec4(albedo, ao);
    outRT1 = vec4(gbuffer_encodeNormal(n), -vViewPosition.z, 1.0);

#ifdef SPECULAR
    outRT2 = vec4(mix(vec3(0.04), base.rgb, metallic), specularExponent(roughness));
#else
    outRT2 = vec4(0.0);
#endif

    vec3 self = vec3(0.0);
#ifdef EMISSIVE
    vec3 emissive = uEmissive;
#ifdef EMISSIVE_MAP
    emissive *= texture(uEmissiveMap, uv).rgb;
#endif
    self += emissive;
#endif
#ifdef LIGHT_MAP
    self += texture(uLightMap, uv).rgb;
#endif
    float glow = 0.0;
#ifdef GLOW
    glow = uGlow;
#ifdef GLOW_MAP
    glow *= texture(uGlowMap, uv).r;
#endif
#endif
    outRT3 = vec4(self, glow);
}
