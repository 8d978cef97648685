// GodRays (reference §4.11, GPU Gems 3 ch. 13): the self-illumination marched towards the light position,
// each sample weighted by Weight * Decay^i, times Color; added onto the image.
uniform sampler2D uRT3;
uniform vec2 uLightPixel; // the light position in pixels, lower-left origin
uniform int uSamples;
uniform float uDensity;
uniform float uWeight;
uniform float uDecay;
uniform vec3 uColour;

out vec4 fragColor;

vec3 fetch(ivec2 size, vec2 p) {
    return max(texelFetch(uRT3, clamp(ivec2(floor(p)), ivec2(0), size - 1), 0).rgb, vec3(0.0));
}

void main() {
    ivec2 size = textureSize(uRT3, 0);
    vec2 p = gl_FragCoord.xy;
    vec2 delta = (p - uLightPixel) * uDensity / float(uSamples);
    vec3 c = fetch(size, p);
    float decay = 1.0;
    for (int i = 0; i < uSamples; ++i) {
        p -= delta;
        c += fetch(size, p) * uWeight * decay;
        decay *= uDecay;
    }
    c *= uColour;
#ifndef NO_DISCARD
    if (c.r == 0.0 && c.g == 0.0 && c.b == 0.0) {
        discard;
    }
#endif
    fragColor = vec4(c, 1.0);
}
