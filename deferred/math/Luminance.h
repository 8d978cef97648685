// Log-average ("geometric mean") luminance of an HDR image, the EndHDR pass's exposure measure:
//   Lavg = exp(mean over counted pixels of log(delta + min(L, kMaxLuminance))),
//   L = dot(rgb, kLuminanceWeights),
// with the original's delta = 1e-4. Unlike the original (which divides NaN-skipped sums by 4, lets +Inf
// through, drops odd rows/columns and shifts its 2x2 fetches), every pixel is counted exactly once, and
// pixels that cannot be measured are excluded and counted: any non-finite channel or luminance (NaN, +-Inf,
// e.g. an FP16 overflow), and negative luminance (negative light from subtractive effects). Alpha is
// ignored.
//
// The GPU reduction that reproduces this (reduceLogLuminanceLikeGpu simulates it in float32, operation for
// operation):
//  - Targets are RGBA32F (not FP16: the counts must be exact integers and the log means need 24 bits). A
//    texel holds (mean log of its valid pixels, number of valid pixels, number of non-finite pixels,
//    unused).
//  - Pass 0 reads the HDR image and writes ceil(W/2) x ceil(H/2): texel (i, j) covers source texels (2i +
//    dx, 2j + dy), dx, dy in {0, 1}, fetched with texelFetch and skipped when outside the source (odd
//    sizes: the last column/row of the output covers one source column/row). For each fetched pixel, in the
//    order (0,0), (1,0), (0,1), (1,1): if rgb is finite and L = dot(rgb, weights) is finite and >= 0, add
//    log(1e-4 + min(L, 65504)) to the sum and 1 to the count, else if it is not finite add 1 to the non-
//    finite count. Output (count > 0 ? sum / count : 0, count, nonFinite, 0).
//  - Each further pass halves with ceil again (ceil(w/2) x ceil(h/2), each axis independently, an axis
//    already 1 stays 1) until 1 x 1: for the existing children k in the same order, W = sum w_k, M = (W > 0
//    ? sum(w_k * m_k) / W : 0), non-finite counts summed. The weights make odd sizes exact.
//  - The 1 x 1 result gives Lavg = (W > 0 ? exp(M) : kNeutralLuminance); the negative count is the
//    remainder.
//  - NaN/Inf tests in GLSL must survive the driver's optimiser, which may assume there are no NaNs (Mesa
//    rewrites !(a <= b) as a > b): test the bits (shaders/common/finite.glsl), not comparisons.
// Counts in float are exact up to 2^24 valid pixels per texel (an image of 16.7 Mpixel); above that the top
// levels' weights round in their 24th bit, which moves the mean by far less than the float arithmetic
// itself.
#pragma once

#include "reference/RefImage.h"

#include <array>
#include <cstdint>

namespace ppfx::deferred {

inline constexpr std::array<double, 3> kLuminanceWeights = {0.2125, 0.7154, 0.0721};
// The original's epsilon inside the log: keeps black pixels at log(1e-4) instead of -Inf, and so also bounds
// the log-average below by 1e-4.
inline constexpr double kLogLuminanceDelta = 1e-4;
// The largest finite FP16 value: brighter (finite) pixels are measured as this bright, so one extreme pixel
// cannot dominate the mean of a frame that an FP16 target could not have held anyway.
inline constexpr double kMaxLuminance = 65504.0;
// The average reported when no pixel could be counted (empty image, all NaN): log 0, i.e. no exposure change.
inline constexpr double kNeutralLuminance = 1.0;

struct LogAverageLuminance {
    double logMean = 0.0;                // mean of log(delta + L) over the counted pixels, 0 when none
    double average = kNeutralLuminance;  // exp(logMean), or kNeutralLuminance when none counted
    std::uint64_t counted = 0;           // pixels that entered the mean
    std::uint64_t excludedNonFinite = 0; // a NaN/Inf channel or a luminance that overflowed
    std::uint64_t excludedNegative = 0;  // finite but negative luminance
};

// Luminance of one pixel, rgb weighted by kLuminanceWeights (alpha ignored).
double luminance(const reference::Rgba& rgba);

// The exact value in float64, with compensated summation so even a 1e8-pixel image's mean is correct to ~1
// ulp.
LogAverageLuminance logAverageLuminance(const reference::RefImage& img);

// Float32 simulation of the GPU reduction described above (the reference for the GLSL passes). Channels are
// converted to float first, as the GPU reads them.
LogAverageLuminance reduceLogLuminanceLikeGpu(const reference::RefImage& img);

} // namespace ppfx::deferred
