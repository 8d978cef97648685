// Down filter: the mean of TAPS taps of SourceColor at TexelKernel[i] (PixelKernel in pixels of SourceColor)
// around this pixel's centre, all four channels. The shipped kernels make exact box filters when the size is
// a multiple of the scale: DownFilter4 taps texel centres at (+-0.5, +-1.5) (4x4 texels), DownFilter8 and
// DownFilter16 tap the midpoints between texel pairs at (+-1, +-3 ...) (8x8 and 16x16 texels, each tap the mean
// of 2x2). Other sizes put the taps between texels; the filtering is done with float weights, so the result is
// the exact mean of bilinear taps at any size and in every format (accumulated as a mean, so values near the float
// maximum do not overflow).
#include "common/postprocess.glsl"
#include "postprocess/BlurFamilySampling.glsl"

#ifndef TAPS
#define TAPS 16
#endif

uniform sampler2D SourceColor;
uniform vec2 TexelKernel[TAPS];

void main() {
    vec4 sum = vec4(0.0);
    for (int i = 0; i < TAPS; ++i) {
        sum += blur_sample(SourceColor, TexelKernel[i]) * (1.0 / float(TAPS)); // the mean, never overflowing
    }
    fragColor = sum;
}
