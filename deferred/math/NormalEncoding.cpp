#include "math/NormalEncoding.h"

#include <algorithm>
#include <cmath>

namespace ppfx::deferred {

namespace {

// Normalise with a pre-scale by the largest component so that neither the squares overflow (1e200) nor
// underflow (1e-200) before the square root; zero and non-finite vectors fall back to the viewer-facing
// normal.
template <typename Vec>
Vec normaliseOrFallback(Vec n) {
    using T = typename Vec::value_type;
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) {
        return Vec(T(0), T(0), T(1));
    }
    const T m = std::max({std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)});
    if (!(m > T(0))) {
        return Vec(T(0), T(0), T(1));
    }
    n /= m;
    return n / std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
}

template <typename Vec2, typename Vec3>
Vec2 encodeImpl(Vec3 n) {
    using T = typename Vec3::value_type;
    n = normaliseOrFallback(n);
    if (n.z >= T(0)) {
        // Seed formula: the denominator is at least sqrt(8) here.
        return Vec2(n.x, n.y) / std::sqrt(T(8) * n.z + T(8)) + T(0.5);
    }
    // Same point, computed from the direction of n.xy and the radius sin(theta/2)/2 = sqrt((1 - n.z)/8).
    const T s = std::sqrt(n.x * n.x + n.y * n.y);
    const T r = std::sqrt((T(1) - n.z) * T(0.125));
    const Vec2 p = s > T(0) ? Vec2(n.x, n.y) * (r / s) : Vec2(r, T(0));
    return p + T(0.5);
}

template <typename Vec2, typename Vec3>
Vec3 decodeImpl(Vec2 enc) {
    using T = typename Vec2::value_type;
    if (!std::isfinite(enc.x) || !std::isfinite(enc.y)) {
        return Vec3(T(0), T(0), T(1));
    }
    // Stored values lie in [0,1]^2; clamping anything else first keeps enc * 4 from overflowing (1e300,
    // 3e38f).
    Vec2 f2 = Vec2(std::clamp(enc.x, T(0), T(1)), std::clamp(enc.y, T(0), T(1))) * T(4) - T(2);
    T f = f2.x * f2.x + f2.y * f2.y;
    if (f > T(4)) {
        // Outside the disc: onto the rim (the back pole). f > 4 keeps the division away from 0.
        f2 *= T(2) / std::sqrt(f);
        f = T(4);
    }
    const T g = std::sqrt(std::max(T(1) - f * T(0.25), T(0)));
    return Vec3(f2.x * g, f2.y * g, T(1) - f * T(0.5));
}

} // namespace

glm::dvec2 encodeNormal(glm::dvec3 n) {
    return encodeImpl<glm::dvec2>(n);
}
glm::dvec3 decodeNormal(glm::dvec2 enc) {
    return decodeImpl<glm::dvec2, glm::dvec3>(enc);
}
glm::vec2 encodeNormalF(glm::vec3 n) {
    return encodeImpl<glm::vec2>(n);
}
glm::vec3 decodeNormalF(glm::vec2 enc) {
    return decodeImpl<glm::vec2, glm::vec3>(enc);
}

} // namespace ppfx::deferred
