// Depth fog (the DepthFog pass, Cg tutorial ch. 9): the fraction f of the surface colour that survives,
// from the linear view depth normalised by the far plane (d in [0, 1] for visible geometry), and the pass's
// blend.
//   Linear:              f = (end - d) / (end - start)
//   Exponential:         f = exp(-d * density)   (the original's 1 / pow(2.71828, x); GLSL should use exp)
//   ExponentialSquared:  f = exp(-(d * density)^2)
// always clamped to [0, 1]. Evaluated as exp(-x) rather than 1 / exp(x), so a huge exponent underflows to 0
// (full fog) instead of going through Inf.
//
// Guards:
//  - d <= 0 or NaN: f = 1. Depth 0 is the cleared GBuffer, the background: no fog on the sky in every mode
//    and for every parameter (the original gets this only with its defaults). d = +Inf gives full fog.
//  - Linear, end <= start (no ramp): a hard step at end, f = 1 for d < end, 0 from end on, the limit of a
//    ramp of vanishing width (the original's FLT_MIN range gives the same step by overflow). start/end are
//    clamped to +-FLT_MAX first (NaN as -FLT_MAX), so end - start cannot overflow.
//  - density <= 0 or NaN: f = 1, no fog (0 is the formula's own value; negative would give f > 1, which the
//    original clamps to the same). density = 1e30 or +Inf: full fog for any d > 0, never 0 * Inf.
//  - zFar <= 0 or NaN in normaliseFogDepth: floored at FLT_MIN as the original; NaN depth counts as
//    background.
#pragma once

#include <array>

namespace ppfx::deferred {

enum class FogMode { Linear, Exponential, ExponentialSquared };

struct FogParams {
    FogMode mode = FogMode::Exponential; // the original's defaults
    double start = 0.0;
    double end = 1.0;
    double density = 1.0;
};

// RT1.b (linear view depth) divided by the far plane, >= 0.
double normaliseFogDepth(double linearDepth, double zFar);

// Surviving fraction of the surface colour, in [0, 1].
double fogFactor(double d, const FogParams& p = {});

// The pass's blend (One, OneMinusSrcAlpha with source (1 - f) * fogColour):
// dst' = (1 - f) * fog.rgb + dst * (1 - (1 - f) * fog.a).
std::array<double, 3> applyFog(const std::array<double, 3>& dst, const std::array<double, 4>& fogColour,
                               double f);

} // namespace ppfx::deferred
