// The first pass of the runtime's identity probe (ChainInstance, EffectWeight 0): it hands the pass under test
// a SourceColor unlike the SceneColor both see, so a pass that returns SceneColor at weight 0 is not taken for
// one that returns its input.
#include "common/postprocess.glsl"

uniform sampler2D SourceColor;

void main() {
    vec4 c = texelFetch(SourceColor, ivec2(gl_FragCoord.xy), 0);
    fragColor = vec4(1.0) - c.gbar;
}
