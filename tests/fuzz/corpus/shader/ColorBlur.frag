// Separable Gaussian blur (GBlurH/V, BloomH/V): BloomScale * sum of BlurWeight[i] * SourceColor at
// TexelKernel[i], all four channels. The kernels are whole pixels, so every tap is a texel centre (clamped at the
// border). The shipped weights are a sigma = 2 Gaussian summing to 0.998975; BloomScale 1.5 brightens by 1.5 per
// pass. Results beyond the float range saturate at +-3e38; NaN stays NaN.
#include "common/postprocess.glsl"
#include "common/finite.glsl"
#include "postprocess/BlurFamilySampling.glsl"

#ifndef TAPS
#define TAPS 13
#endif

uniform sampler2D SourceColor;
uniform vec2 TexelKernel[TAPS];
uniform float BlurWeight[TAPS];
uniform float BloomScale;

void main() {
    vec4 sum = vec4(0.0);
    for (int i = 0; i < TAPS; ++i) {
        sum += BlurWeight[i] * blur_sample(SourceColor, TexelKernel[i]);
    }
    fragColor = ppfx_saturateKeepNan(BloomScale * sum, 3.0e38); // a huge BloomScale saturates, not Inf; NaN stays
}
