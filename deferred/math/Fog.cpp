#include "math/Fog.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfx::deferred {

namespace {

constexpr double kMaxFloat = std::numeric_limits<float>::max();

// Clamp that maps NaN to lo (std::clamp would pass it through).
double clampOr(double v, double lo, double hi) {
    return v >= lo ? std::min(v, hi) : lo;
}

} // namespace

double normaliseFogDepth(double linearDepth, double zFar) {
    const double far =
        std::max(std::isnan(zFar) ? 0.0 : zFar, static_cast<double>(std::numeric_limits<float>::min()));
    return linearDepth > 0.0 ? linearDepth / far : 0.0; // NaN, negative -> background
}

double fogFactor(double d, const FogParams& p) {
    if (!(d > 0.0)) {
        return 1.0;
    }
    switch (p.mode) {
    case FogMode::Linear: {
        const double start = clampOr(p.start, -kMaxFloat, kMaxFloat);
        const double end = clampOr(p.end, -kMaxFloat, kMaxFloat);
        const double range = end - start;
        if (!(range > 0.0)) {
            return d < end ? 1.0 : 0.0;
        }
        // end - d may be -Inf for d = +Inf: the clamp turns it into full fog.
        return std::clamp((end - d) / range, 0.0, 1.0);
    }
    case FogMode::Exponential:
    case FogMode::ExponentialSquared: {
        if (!(p.density > 0.0)) {
            return 1.0;
        }
        const double x = d * p.density; // > 0, possibly +Inf
        return std::exp(p.mode == FogMode::Exponential ? -x : -(x * x));
    }
    }
    return 1.0;
}

std::array<double, 3> applyFog(const std::array<double, 3>& dst, const std::array<double, 4>& fogColour,
                               double f) {
    const double fog = 1.0 - clampOr(f, 0.0, 1.0); // a NaN factor is treated as full fog
    std::array<double, 3> out;
    for (int i = 0; i < 3; ++i) {
        out[i] = fog * fogColour[i] + dst[i] * (1.0 - fog * fogColour[3]);
    }
    return out;
}

} // namespace ppfx::deferred
