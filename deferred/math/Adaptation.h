// Light adaptation over frames (Pattanaik et al. 2000's exponential decay towards the current scene
// luminance), as the original's HDRLightAdaptation pass: one adapted luminance, one rate (no separate
// rod/cone constants).
//
//   Lad' = Lad + (Lavg - Lad) * (1 - exp(-dt * rate))
//
// rate is the original's Tau attribute (default 0.5), which the shader multiplies by dt: it is a rate in
// 1/s, the time constant is 1 / rate = 2 s. adaptationRateFromTimeConstant() converts from a time constant
// for callers that think in tau. The blend is evaluated as Lad * e + Lavg * (1 - e), e = exp(-x), 1 - e =
// -expm1(-x), which is exact at both ends (e = 1 returns Lad, e = 0 returns Lavg) and accurate for tiny x.
//
// Guards (none of them may extrapolate, the original's unstable case, reference §5.18):
//  - dt <= 0 or NaN: no change. Decision: clamp, not refuse. A negative step comes from a timer reset or a
//    sequence played backwards; it is harmless, and a per-frame error path for it would be worse than
//    ignoring it.
//  - rate <= 0 or NaN: no adaptation (the limit of the formula at rate 0). rate = +Inf or dt * rate
//    overflowing: instant adaptation, exactly Lavg. dt = 0 returns first, so 0 * Inf never happens.
//  - Luminances are clamped to [0, FLT_MAX] (the L32F targets), so the blend cannot overflow. A non-finite
//    or negative previous value (first frame, corrupted state) is replaced by the current one, as the
//    original's first frame does; a non-finite current value keeps the previous one; neither usable gives
//    kNeutralLuminance.
#pragma once

#include <cstdint>

namespace ppfx::deferred {

inline constexpr double kDefaultAdaptationRate = 0.5; // 1/s, the original's Tau

// tau <= 0 means instant (+Inf rate); tau = +Inf or NaN means never (rate 0).
double adaptationRateFromTimeConstant(double tau);

// One frame of dt seconds.
double adaptLuminance(double adapted, double current, double dt, double rate = kDefaultAdaptationRate);

// Closed form of `frames` steps of dt with a constant current luminance: Lad * e^N + Lavg * (1 - e^N).
double adaptLuminanceOverFrames(double adapted, double current, double dt, std::uint64_t frames,
                                double rate = kDefaultAdaptationRate);

} // namespace ppfx::deferred
