// Reinhard's photographic tone reproduction (Reinhard et al. 2002, eqs. 2 and 4) and the display gamma, as
// the EndHDR pass applies them, in float64 with every parameter guarded so that finite input never gives
// NaN/Inf.
//
//   k  = key / Lavg                      (eq. 2's a / Lw)
//   Ls = k * L                           (scaled luminance)
//   Ld = Ls * (1 + Ls / Lw^2) / (1 + Ls) (eq. 4), Lw = k * whiteLevel
// The white level is given in scene luminance, as the original's WhiteLevel attribute (default 100): a
// pixel as bright as whiteLevel maps to exactly Ld = 1 whatever the exposure. reinhard() is eq. 4 alone,
// with the white point already in scaled units.
//
// Guards (each replaces a NaN/Inf of the original, reference §5.1/§5.7):
//  - rgb channels: NaN -> 0, negative -> 0 (there is no negative light to display), capped at FLT_MAX (what
//    a float target can hold). So L >= 0 always.
//  - Lavg: clamped to [kLogLuminanceDelta, FLT_MAX]; NaN counts as the lower bound. 1e-4 is the smallest
//    value the log-average can produce (its delta), so a user's Lavg = 0 means "as dark as measurable" (a
//    bright image) and not the original's k = 0 and 0/0 = NaN. Lavg = Inf (the original's overflow case)
//    gives k ~ 0: black.
//  - key: NaN or negative -> 0, capped at FLT_MAX; key = 0 means no exposure: black, finite.
//  - whiteLevel: NaN or <= 0 -> kMinWhite, capped at FLT_MAX. As the white level goes to 0 everything burns
//    out to white, so the tiny positive limit continues that; the original's Ls / 0 gave Inf or 0/0 = NaN.
//    The scaled white point is floored at kMinWhite too, so Ls / Lw^2 is computed as (Ls / Lw) / Lw and
//    cannot overflow in double even for key = 1e30, nor become 0/0 for key = 0.
//  - Colour: scaled by Ld / L, computed as k (1 + Ls / Lw^2) / (1 + Ls), the same ratio without the
//    division by L, so L = 0 needs no special case (its limit k is finite and multiplies 0). Result clamped
//    to [0, 1] as the pass writes it.
//  - gamma: NaN or <= 0 -> 1 (no correction: such a value cannot be a display gamma; the original turned it
//    into pow(x, FLT_MIN) = a white image). Input clamped to [0, 1] (NaN -> 0), so pow never sees a
//    negative base.
#pragma once

#include <array>

namespace ppfx::deferred {

using Rgb = std::array<double, 3>;

inline constexpr double kDefaultKey = 0.72;
inline constexpr double kDefaultWhiteLevel = 100.0;
inline constexpr double kDefaultGamma = 2.2;
inline constexpr double kMinWhite = 1e-30;

// How the tone-mapped luminance is applied to colour.
enum class ColourScaling {
    LuminanceRatio, // rgb * Ld / L: Reinhard's operator, keeps chromaticity, luminance becomes Ld
    Original, // rgb * Ld: the original pass's look (brightens colour by Ld, not to Ld) [QUIRK kept on demand]
};

struct ToneMapParams {
    double key = kDefaultKey;
    double whiteLevel = kDefaultWhiteLevel; // scene luminance that maps to display white
    ColourScaling scaling = ColourScaling::LuminanceRatio;
};

// Eq. 4 in scaled units: ls >= 0, white > 0 (both guarded as above).
double reinhard(double ls, double whiteScaled);
// Display luminance Ld for scene luminance l at average lavg (not clamped: Ld > 1 above the white level).
double toneMapLuminance(double l, double lavg, const ToneMapParams& p = {});
// The pass's colour output, in [0, 1].
Rgb toneMap(const Rgb& rgb, double lavg, const ToneMapParams& p = {});
// pow(x, 1 / gamma) on [0, 1].
double gammaEncode(double x, double gamma = kDefaultGamma);

} // namespace ppfx::deferred
