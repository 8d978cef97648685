// DOF, step 1 (reference §4.14): the image with the blurriness a in alpha (0 = fully blurred in front, 0.5 in
// focus, 0.5 + cutoff / 2 behind). Written into DOF's own target, so the image's alpha survives and the
// original's stale-RGB bug cannot happen. The background (depth 0) counts as infinitely far.
uniform sampler2D uImage;
uniform sampler2D uRT1;
uniform float uNear;
uniform float uFocal;
uniform float uFar;
uniform float uCutoff;

out vec4 fragColor;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float z = texelFetch(uRT1, p, 0).b;
    float f;
    if (!(z > 0.0)) {
        f = uCutoff;
    } else if (z < uFocal) {
        f = (z - uFocal) / max(uFocal - uNear, 1.17549435e-38);
    } else {
        f = clamp((z - uFocal) / max(uFar - uFocal, 1.17549435e-38), 0.0, uCutoff);
    }
    float a = clamp(0.5 * f + 0.5, 0.0, 1.0);
    fragColor = vec4(texelFetch(uImage, p, 0).rgb, a);
}
