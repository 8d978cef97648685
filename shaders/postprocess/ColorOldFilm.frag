// Old film: a shuddering, flickering, vignetted, yellowed grey image with dust (BlipsSampler) and scratches
// (ScratchSampler). Timer (seconds) and ScratchPos come from the PostProcessOldFilm class. Distances are in
// pixels of the target (TargetDimension), as in the original; the vignette is therefore wider than tall.
// All lookups filter in the shader (common/sampling.glsl): the film textures are strongly magnified, and
// hardware 8-bit filter weights would put the result 1-2 LSB off its formula. Blips clamp, scratches repeat.
#include "common/postprocess.glsl"
#include "common/sampling.glsl"

uniform sampler2D SourceColor;
uniform sampler2D BlipsSampler;
uniform sampler2D ScratchSampler;
uniform vec2 TargetDimension;
uniform float Timer;
uniform float ScratchPos;
uniform float CenterS;
uniform float CenterT;
uniform float EffectWeight;

void main() {
    float t = Timer;
    vec2 shudder = vec2(sin(150.0 * t), sin(10.0 * t)) / 500.0; // 0.2 % of the size
    float brightness = clamp(3.0 * sin(1.5 * t), 0.8, 1.0);
    vec2 blipCoord = 2.0 * vTexCoord + vec2(sin(30.0 * t) + cos(t), cos(20.0 * t) + sin(t));
    vec2 scratchCoord = vec2(vTexCoord.x, ScratchPos);

    vec4 original = ppfx_bilinearClamp(SourceColor, vTexCoord);
    vec4 c = ppfx_bilinearClamp(SourceColor, vTexCoord + shudder);
    float grey = (c.r + c.g + c.b) / 3.0;
    vec3 film = vec3(grey, grey, 0.65 * grey) * brightness;

    vec2 centre = vec2(CenterS, CenterT) * TargetDimension;
    vec2 d = vTexCoord * TargetDimension - centre;
    float reach = 3.0 * centre.x * centre.x;
    film *= 1.0 - smoothstep(0.0, reach, dot(d, d));

    film *= ppfx_bilinearClamp(BlipsSampler, blipCoord).rgb;
    film *= ppfx_bilinearRepeat(ScratchSampler, scratchCoord).rgb;
    fragColor = vec4(ppfx_blend(original.rgb, film, EffectWeight), original.a);
}
