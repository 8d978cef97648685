// One direction of the separable 13-tap Gaussian of the Glow, DOF and bloom blurs (sigma 2 texels, weights
// normalised to 1 on the CPU), texel-aligned taps clamped at the edges, all four channels.
uniform sampler2D uSource;
uniform ivec2 uDirection; // (1,0) or (0,1)
uniform float uWeights[13];

out vec4 fragColor;

void main() {
    ivec2 size = textureSize(uSource, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 sum = vec4(0.0);
    for (int i = 0; i < 13; ++i) {
        ivec2 q = clamp(p + uDirection * (i - 6), ivec2(0), size - 1);
        sum += uWeights[i] * texelFetch(uSource, q, 0);
    }
    fragColor = sum;
}
