// The scene's lat-long environment behind the geometry (the original's SRPBackgroundBitmap role), where the
// GBuffer has no surface (depth 0). Directions from the camera: perspective rays through each pixel, or the
// view direction of an orthographic camera.
#include "deferred/gbuffer.glsl"

uniform sampler2D uRT1;
uniform sampler2D uEnvironment;
uniform mat4 uInverseView;
uniform bool uOrthographic;

in vec2 vUv;
out vec4 fragColor;

const float kPi = 3.14159265358979;

void main() {
    if (texelFetch(uRT1, ivec2(gl_FragCoord.xy), 0).b > 0.0) {
        discard;
    }
    vec3 d = uOrthographic ? vec3(0.0, 0.0, -1.0) : normalize(vec3((vUv * 2.0 - 1.0) * ppfx_RayScale, -1.0));
    vec3 w = normalize(mat3(uInverseView) * d);
    vec2 uv = vec2(0.5 + atan(w.x, -w.z) / (2.0 * kPi), 0.5 + asin(clamp(w.y, -1.0, 1.0)) / kPi);
    fragColor = vec4(textureLod(uEnvironment, uv, 0.0).rgb, 1.0);
}
