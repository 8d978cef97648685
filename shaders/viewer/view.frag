// The viewer's picture: the input left of the split and the chain's output right of it, zoomed and panned,
// nearest texels when magnified (so single pixels can be looked at), bilinear when minified. Linear-light
// images are encoded for the sRGB window; sRGB-encoded ones are shown as stored.
#include "common/colour.glsl"

uniform sampler2D uBefore;
uniform sampler2D uAfter;
uniform bool uBeforeLinear;
uniform bool uAfterLinear;
uniform float uSplit;  // window x of the divider; the output is right of it
uniform float uZoom;   // window pixels per image pixel
uniform vec2 uOffset;  // window position of the image's lower-left corner
uniform vec2 uWindow;  // window size in pixels

out vec4 fragColor;

vec3 fetch(sampler2D s, vec2 p) {
    vec2 size = vec2(textureSize(s, 0));
    if (uZoom >= 1.0) {
        return texelFetch(s, ivec2(floor(p)), 0).rgb;
    }
    return texture(s, p / size).rgb;
}

void main() {
    vec2 p = (gl_FragCoord.xy - uOffset) / uZoom;
    vec2 size = vec2(textureSize(uAfter, 0));
    if (any(lessThan(p, vec2(0.0))) || any(greaterThanEqual(p, size))) {
        fragColor = vec4(0.18, 0.18, 0.18, 1.0);
        return;
    }
    bool before = gl_FragCoord.x < uSplit;
    vec3 c = before ? fetch(uBefore, p) : fetch(uAfter, p);
    bool linear = before ? uBeforeLinear : uAfterLinear;
    if (linear) {
        c = ppfx_linearToSrgb(clamp(c, 0.0, 1.0));
    }
    if (abs(gl_FragCoord.x - uSplit) < 1.0) {
        c = vec3(1.0, 0.8, 0.1); // the divider
    }
    fragColor = vec4(c, 1.0);
}
