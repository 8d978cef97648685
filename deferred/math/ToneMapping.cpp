#include "math/ToneMapping.h"

#include "math/Luminance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfx::deferred {

namespace {

constexpr double kMaxFloat = std::numeric_limits<float>::max();

// NaN -> lo, otherwise clamped; std::clamp would pass NaN through.
double clampOr(double v, double lo, double hi) {
    return v >= lo ? std::min(v, hi) : lo;
}

struct Scaled {
    double k;     // key / Lavg
    double ls;    // k * L
    double white; // k * whiteLevel, floored
};

Scaled scale(double l, double lavg, const ToneMapParams& p) {
    const double key = clampOr(p.key, 0.0, kMaxFloat);
    const double avg = clampOr(lavg, kLogLuminanceDelta, kMaxFloat);
    const double white = clampOr(p.whiteLevel, kMinWhite, kMaxFloat);
    const double k = key / avg; // <= 3.4e42
    return {k, k * clampOr(l, 0.0, kMaxFloat), std::max(k * white, kMinWhite)};
}

// (1 + Ls / Lw^2) / (1 + Ls): Ld / Ls, bounded by 1 + 1e81 / 1e-60 in double.
double ratioToScaled(double ls, double whiteScaled) {
    return (1.0 + (ls / whiteScaled) / whiteScaled) / (1.0 + ls);
}

} // namespace

double reinhard(double ls, double whiteScaled) {
    const double l = clampOr(ls, 0.0, kMaxFloat);
    const double w = clampOr(whiteScaled, kMinWhite, kMaxFloat);
    return l * ratioToScaled(l, w);
}

double toneMapLuminance(double l, double lavg, const ToneMapParams& p) {
    const Scaled s = scale(l, lavg, p);
    return s.ls * ratioToScaled(s.ls, s.white);
}

Rgb toneMap(const Rgb& rgb, double lavg, const ToneMapParams& p) {
    Rgb c;
    for (int i = 0; i < 3; ++i) {
        c[i] = clampOr(rgb[i], 0.0, kMaxFloat);
    }
    const double l = c[0] * kLuminanceWeights[0] + c[1] * kLuminanceWeights[1] + c[2] * kLuminanceWeights[2];
    const Scaled s = scale(l, lavg, p);
    const double ratio = ratioToScaled(s.ls, s.white);
    // Ld / L = k * ratio; Ld = Ls * ratio.
    const double factor = p.scaling == ColourScaling::LuminanceRatio ? s.k * ratio : s.ls * ratio;
    for (double& v : c) {
        v = std::clamp(v * factor, 0.0, 1.0);
    }
    return c;
}

double gammaEncode(double x, double gamma) {
    const double g = gamma > 0.0 ? gamma : 1.0;
    return std::pow(clampOr(x, 0.0, 1.0), 1.0 / g);
}

} // namespace ppfx::deferred
