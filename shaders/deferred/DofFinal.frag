// DOF, step 3 (reference §4.14): 8 Poisson taps within r = |10 a - 5| pixels, each a mix of the sharp image
// and the blurred one by the tap's own blurriness; taps sharper than the centre count less, so sharp
// foreground does not bleed. EffectWeight mixes with the sharp image. Variants: DEBUG_DEPTH_BLUR (shows a),
// DEBUG_BLUR (shows the blurred image).
uniform sampler2D uFactorImage; // rgb + blurriness, bilinear
uniform sampler2D uBlur;        // the downscaled, blurred factor image, bilinear
uniform sampler2D uImage;       // the image before DOF, for its alpha
uniform float uEffectWeight;

out vec4 fragColor;

// The library's DepthOfField taps: the original's with its repeated tap replaced, so they average to 0.
const vec2 kTaps[8] = vec2[8](vec2(0.7, -0.2), vec2(0.1, -0.9), vec2(0.3, 0.8), vec2(0.8, 0.3), vec2(-0.7, 0.4),
                              vec2(-0.4, 0.6), vec2(-0.8, -0.5), vec2(0.0, -0.5));

void main() {
    vec2 size = vec2(textureSize(uFactorImage, 0));
    vec2 uv = gl_FragCoord.xy / size;
    vec4 c = texture(uFactorImage, uv);
    float alpha = texelFetch(uImage, ivec2(gl_FragCoord.xy), 0).a;
#ifdef DEBUG_DEPTH_BLUR
    fragColor = vec4(vec3(c.a), alpha);
    return;
#endif
#ifdef DEBUG_BLUR
    fragColor = vec4(texture(uBlur, uv).rgb, alpha);
    return;
#endif
    float radius = abs(c.a * 10.0 - 5.0);
    vec3 sum = vec3(0.0);
    float weights = 0.0;
    for (int i = 0; i < 8; ++i) {
        vec2 o = kTaps[i] * radius / size;
        vec4 lo = texture(uBlur, uv + 0.4 * o);
        vec4 hi = texture(uFactorImage, uv + o);
        vec4 tap = mix(hi, lo, abs(2.0 * clamp(hi.a, 0.0, 1.0) - 1.0));
        float ta = clamp(tap.a, 0.0, 1.0);
        float w = (ta >= c.a ? 1.0 : abs(2.0 * ta - 1.0)) * 0.125;
        sum += w * tap.rgb;
        weights += w;
    }
    vec3 blurred = weights > 1e-7 ? sum / weights : c.rgb;
    fragColor = vec4(mix(c.rgb, blurred, uEffectWeight), alpha);
}
