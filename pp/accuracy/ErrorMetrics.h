// The error measures of the work-precision report (docs/accuracy.md): a GPU result against its float64
// reference, in the chain's working space (max absolute, RMSE, max relative, PSNR) and on the 8-bit output
// file (max error in LSBs).
#pragma once

#include "reference/RefImage.h"

#include <cstdint>
#include <vector>

namespace ppfx::accuracy {

struct ErrorMetrics {
    double maxAbs = 0.0; // max |gpu - ref| over the compared channels (working space)
    double rmse = 0.0;   // sqrt(mean((gpu - ref)^2))
    // max |gpu - ref| / max(1, |ref|): absolute below 1, relative above (the form of tests/data/tolerances).
    double maxRel = 0.0;
    double psnr = 0.0; // 10 log10(1 / MSE) dB: peak 1 (nominal white); +inf when the images agree exactly
    double lsb8 = 0.0; // max |gpu8 - 255 clamp(ref, 0, 1)| on the 8-bit output, in LSBs
    // Samples where one side is finite and the other is not (counted as infinite error).
    std::uint64_t nonFinite = 0;
    std::uint64_t samples = 0;
    // Samples whose relative error exceeds the threshold given to workingError (0 when none was given).
    std::uint64_t beyond = 0;
    // Where the largest relative error is: pixel (top-left origin, as in files), channel, both values.
    int worstX = -1;
    int worstY = -1;
    int worstChannel = -1;
    double worstGpu = 0.0;
    double worstRef = 0.0;
};

// Working-space measures of gpu against ref over the first `channels` channels (3: RGB, 4: RGBA). A sample
// where both are NaN, or both the same infinity, counts as equal; where only one is finite the error is
// infinite (maxAbs, maxRel, rmse become +inf and psnr -inf). The sizes must agree (else all measures +inf).
// Samples with a relative error above relThreshold (when it is above 0) are counted in `beyond`.
ErrorMetrics workingError(const reference::RefImage& gpu, const reference::RefImage& ref, int channels,
                          double relThreshold = 0.0);

// Max error in 8-bit LSBs: gpu8 holds the 8-bit output as read back (values k/255), ref the reference in the
// output encoding, unrounded; the reference is clamped to [0, 1] as the file stores it. A perfect result
// scores at most 0.5 (the file's own rounding).
double lsbError8(const reference::RefImage& gpu8, const reference::RefImage& ref, int channels);

// 10 log10(peak^2 / mse); +inf for mse 0.
double psnrFromMse(double mse, double peak = 1.0);

// The median of v (the mean of the middle two for an even count); 0 for none.
double median(std::vector<double> v);

} // namespace ppfx::accuracy
