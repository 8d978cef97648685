// One face of the environment's cube map from its lat-long image (the GBuffer's CUBE_REFLECTION_MAP samples
// the cube: no seam at the lat-long's wrap and no pole singularity in the filtering). Face directions follow
// the GL cube map convention (the spec's major axis table), texel centres at (s, t) in [-1, 1].
uniform sampler2D uLatLong;
uniform int uFace; // 0..5: +X, -X, +Y, -Y, +Z, -Z
uniform float uSize;

out vec4 fragColor;

const float kPi = 3.14159265358979;

void main() {
    vec2 st = gl_FragCoord.xy / uSize * 2.0 - 1.0;
    float s = st.x;
    float t = st.y;
    vec3 d;
    if (uFace == 0) {
        d = vec3(1.0, -t, -s);
    } else if (uFace == 1) {
        d = vec3(-1.0, -t, s);
    } else if (uFace == 2) {
        d = vec3(s, 1.0, t);
    } else if (uFace == 3) {
        d = vec3(s, -1.0, -t);
    } else if (uFace == 4) {
        d = vec3(s, -t, 1.0);
    } else {
        d = vec3(-s, -t, -1.0);
    }
    d = normalize(d);
    vec2 uv = vec2(0.5 + atan(d.x, -d.z) / (2.0 * kPi), 0.5 + asin(clamp(d.y, -1.0, 1.0)) / kPi);
    fragColor = vec4(textureLod(uLatLong, uv, 0.0).rgb, 1.0);
}
