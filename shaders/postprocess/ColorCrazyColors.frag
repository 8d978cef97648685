// Crazy colours: the colour is multiplied by moving waves, first along y, then along x (u = pixel position /
// TargetDimension, T = Timer in seconds):
//   y: r *= SclY.r sin(u.y OffY.r + T SpdY.r), g *= SclY.g cos(u.y OffY.g + T SpdY.g), b *= SclY.b sin(...)
//   x: r *= SclX.r cos(u.x OffX.r - T SpdX.r), g *= SclX.g sin(u.x OffX.g - T SpdX.g), b *= SclX.b sin(...)
// Negative results stay in float chains. Alpha kept.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform float Timer;
uniform vec3 ColorScaleX;
uniform vec3 ColorSpeedX;
uniform vec3 ColorOffsetX;
uniform vec3 ColorScaleY;
uniform vec3 ColorSpeedY;
uniform vec3 ColorOffsetY;
uniform vec2 TargetDimension;
uniform float EffectWeight;

void main() {
    vec4 c = ppfx_texelAtPixel(SourceColor, vTexCoord, TargetDimension);
    vec2 u = gl_FragCoord.xy / max(TargetDimension, vec2(1.0));
    vec3 ay = u.y * ColorOffsetY + Timer * ColorSpeedY;
    vec3 ax = u.x * ColorOffsetX - Timer * ColorSpeedX;
    vec3 waveY = ColorScaleY * vec3(sin(ay.r), cos(ay.g), sin(ay.b));
    vec3 waveX = ColorScaleX * vec3(cos(ax.r), sin(ax.g), sin(ax.b));
    fragColor = vec4(ppfx_blend(c.rgb, c.rgb * waveY * waveX, EffectWeight), c.a);
}
