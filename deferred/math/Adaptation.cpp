#include "math/Adaptation.h"

#include "math/Luminance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfx::deferred {

namespace {

constexpr double kMaxFloat = std::numeric_limits<float>::max();

bool usable(double l) {
    return std::isfinite(l) && l >= 0.0;
}

// Blend for an exponent x = elapsed * rate >= 0 (possibly +Inf), after the luminance guards.
double blend(double adapted, double current, double x) {
    if (!usable(current)) {
        return usable(adapted) ? std::min(adapted, kMaxFloat) : kNeutralLuminance;
    }
    const double cur = std::min(current, kMaxFloat);
    if (!usable(adapted)) {
        return cur;
    }
    const double prev = std::min(adapted, kMaxFloat);
    const double e = std::exp(-x); // in [0, 1]; 0 for x = +Inf
    const double oneMinusE = -std::expm1(-x);
    return prev * e + cur * oneMinusE;
}

double sanitisedRate(double rate) {
    return rate > 0.0 ? rate : 0.0;
} // NaN, negative -> 0

} // namespace

double adaptationRateFromTimeConstant(double tau) {
    if (std::isnan(tau)) {
        return 0.0;
    }
    return tau > 0.0 ? 1.0 / tau : std::numeric_limits<double>::infinity();
}

double adaptLuminance(double adapted, double current, double dt, double rate) {
    const double r = sanitisedRate(rate);
    if (!(dt > 0.0) || r == 0.0) {
        return blend(adapted, current, 0.0);
    }
    return blend(adapted, current, dt * r); // Inf when it overflows: reaches current
}

double adaptLuminanceOverFrames(double adapted, double current, double dt, std::uint64_t frames,
                                double rate) {
    const double r = sanitisedRate(rate);
    if (!(dt > 0.0) || r == 0.0 || frames == 0) {
        return blend(adapted, current, 0.0);
    }
    return blend(adapted, current, static_cast<double>(frames) * dt * r);
}

} // namespace ppfx::deferred
