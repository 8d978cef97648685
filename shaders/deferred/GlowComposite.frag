// Glow's composite (reference §4.8): the blurred self-illumination weighted by its blurred glow factor and
// GlowFactor, added onto the image. Zero contributions are discarded unless NO_DISCARD.
uniform sampler2D uBlur;
uniform float uGlowFactor;
uniform vec2 uImageSize;

out vec4 fragColor;

void main() {
    vec4 b = texture(uBlur, gl_FragCoord.xy / uImageSize);
    float g = max(b.a, 0.0) * uGlowFactor;
    vec3 c = max(b.rgb, vec3(0.0)) * g;
#ifndef NO_DISCARD
    if (g == 0.0 || (c.r == 0.0 && c.g == 0.0 && c.b == 0.0)) {
        discard;
    }
#endif
    fragColor = vec4(c, g != 0.0 ? 1.0 : 0.0);
}
