// The GBuffer normal encoding: round trips over the whole sphere in double, float32 and FP16 storage, the
// back pole that the seed's formula divides by zero at, and decodes of arbitrary stored values.
#include "image/Image.h"
#include "math/NormalEncoding.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <vector>

namespace {

using ppfx::deferred::decodeNormal;
using ppfx::deferred::decodeNormalF;
using ppfx::deferred::encodeNormal;
using ppfx::deferred::encodeNormalF;

// Fibonacci sphere plus the exact poles and the axis points, the cases a lattice misses.
std::vector<glm::dvec3> sphereNormals() {
    constexpr int kCount = 100000;
    std::vector<glm::dvec3> ns;
    ns.reserve(kCount + 8);
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kCount; ++i) {
        const double z = 1.0 - (2.0 * i + 1.0) / kCount;
        const double r = std::sqrt(1.0 - z * z);
        const double phi = golden * i;
        ns.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
    for (const glm::dvec3 a : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0),
                               glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0)}) {
        ns.push_back(a);
    }
    // Almost the back pole: in float n.z rounds to -1 while n.xy is not zero (the seed's encode gives
    // garbage).
    ns.push_back(glm::normalize(glm::dvec3(1e-4, -2e-4, -1.0)));
    ns.push_back(glm::normalize(glm::dvec3(-3e-9, 1e-9, -1.0)));
    return ns;
}

// Angle between two directions, accurate for tiny and for near-pi angles.
double angle(glm::dvec3 a, glm::dvec3 b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

float viaHalf(float v) {
    return ppfx::image::halfToFloat(ppfx::image::floatToHalf(v));
}

struct Errors {
    double all = 0.0;   // max angular error over the sphere
    double hemi = 0.0;  // over the front hemisphere n.z >= 0, where visible surfaces' normals are
    double front = 0.0; // over n.z >= -0.9 (everything but a 26-degree cap around the back pole)
    double unit = 0.0;  // max | |n| - 1 |
};

template <typename RoundTrip>
Errors measure(RoundTrip roundTrip) {
    Errors e;
    for (const glm::dvec3& n : sphereNormals()) {
        const glm::dvec3 d = roundTrip(n);
        EXPECT_TRUE(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z))
            << n.x << " " << n.y << " " << n.z;
        const double a = angle(n, d);
        e.all = std::max(e.all, a);
        if (n.z >= 0.0) {
            e.hemi = std::max(e.hemi, a);
        }
        if (n.z >= -0.9) {
            e.front = std::max(e.front, a);
        }
        e.unit = std::max(e.unit, std::fabs(glm::length(d) - 1.0));
    }
    return e;
}

void report(const char* what, const Errors& e) {
    std::printf("[ measured ] %s: max angle %.3g rad (%.3g deg), n.z >= 0: %.3g rad, n.z >= -0.9: %.3g rad, "
                "unit length %.3g\n",
                what, e.all, e.all * 180.0 / std::numbers::pi, e.hemi, e.front, e.unit);
}

// Near the back pole the projection's radius is 1/2 - theta'^2/16 (theta' the angle from the pole), so a
// storage or rounding error e of enc costs an angle of up to 4 sqrt(e): that is the bound over the whole
// sphere, with e half an ulp of enc near 1 (2^-53, 2^-24, and 2^-12 for FP16). Elsewhere the error is a small
// multiple of e. The bounds below are the measured maxima (printed) with a margin of about 1.5.
TEST(DeferredMathNormalEncoding, RoundTripDouble) {
    const Errors e = measure([](glm::dvec3 n) { return decodeNormal(encodeNormal(n)); });
    report("double", e);
    // Measured 3.2e-9: the point 3.2e-9 rad from the back pole decodes onto the pole, its enc differs from
    // the rim by 6e-19, below an ulp (4 sqrt(2^-53) = 4.2e-8 is the theoretical worst).
    EXPECT_LT(e.all, 5e-9);
    EXPECT_LT(e.hemi, 1.5e-15); // measured 9.0e-16
    EXPECT_LT(e.front, 5e-15);  // measured 3.3e-15
    EXPECT_LT(e.unit, 4e-16);   // measured 2.2e-16
}

TEST(DeferredMathNormalEncoding, RoundTripFloat32) {
    const Errors e =
        measure([](glm::dvec3 n) { return glm::dvec3(decodeNormalF(encodeNormalF(glm::vec3(n)))); });
    report("float32", e);
    EXPECT_LT(e.all, 9.8e-4);   // measured 6.9e-4, theory 4 sqrt(2^-24) = 9.8e-4
    EXPECT_LT(e.hemi, 7.5e-7);  // measured 4.8e-7
    EXPECT_LT(e.front, 2.3e-6); // measured 1.5e-6
    EXPECT_LT(e.unit, 2e-7);    // measured 1.2e-7
}

TEST(DeferredMathNormalEncoding, RoundTripHalfStorage) {
    // Round to nearest, as our floatToHalf; a driver that truncates when writing FP16 targets doubles e.
    const Errors e = measure([](glm::dvec3 n) {
        const glm::vec2 enc = encodeNormalF(glm::vec3(n));
        return glm::dvec3(decodeNormalF(glm::vec2(viaHalf(enc.x), viaHalf(enc.y))));
    });
    report("fp16 storage", e);
    EXPECT_LT(e.all, 0.0625);   // measured 0.058 (3.3 degrees), theory 4 sqrt(2^-12) = 0.0625
    EXPECT_LT(e.hemi, 2.7e-3);  // measured 1.8e-3 (0.10 degrees)
    EXPECT_LT(e.front, 7.6e-3); // measured 5.1e-3
    EXPECT_LT(e.unit, 2e-7);    // the decode is unit length whatever it is given
}

TEST(DeferredMathNormalEncoding, BackPoleIsExactAndNotTheFrontPole) {
    // The seed divides by sqrt(8 * -1 + 8) = 0 here; a merely guarded denominator would give (0.5, 0.5), i.e.
    // +z.
    const glm::dvec2 enc = encodeNormal({0.0, 0.0, -1.0});
    EXPECT_EQ(enc, glm::dvec2(1.0, 0.5));
    EXPECT_EQ(decodeNormal(enc), glm::dvec3(0.0, 0.0, -1.0));
    const glm::vec2 encF = encodeNormalF({0.0f, 0.0f, -1.0f});
    EXPECT_EQ(encF, glm::vec2(1.0f, 0.5f));
    EXPECT_EQ(decodeNormalF(encF), glm::vec3(0.0f, 0.0f, -1.0f));
    EXPECT_EQ(decodeNormalF(glm::vec2(viaHalf(encF.x), viaHalf(encF.y))), glm::vec3(0.0f, 0.0f, -1.0f));
    // The front pole is the centre.
    EXPECT_EQ(encodeNormal({0.0, 0.0, 1.0}), glm::dvec2(0.5, 0.5));
    EXPECT_EQ(decodeNormal({0.5, 0.5}), glm::dvec3(0.0, 0.0, 1.0));
}

TEST(DeferredMathNormalEncoding, MatchesTheSeedFormulaWhereItIsDefined) {
    // The seed's decode for points inside the disc, the seed's encode away from the back pole.
    for (const glm::dvec3& n : sphereNormals()) {
        if (n.z < -0.99) {
            continue;
        }
        const glm::dvec2 seedEnc = glm::dvec2(n.x, n.y) / std::sqrt(8.0 * n.z + 8.0) + 0.5;
        const glm::dvec2 enc = encodeNormal(n);
        ASSERT_NEAR(enc.x, seedEnc.x, 1e-15);
        ASSERT_NEAR(enc.y, seedEnc.y, 1e-15);
        const glm::dvec2 f = enc * 4.0 - 2.0;
        const double d = glm::dot(f, f);
        const double g = std::sqrt(1.0 - d / 4.0);
        const glm::dvec3 seedDec(f * g, 1.0 - d / 2.0);
        ASSERT_LT(glm::length(decodeNormal(enc) - seedDec), 1e-15);
    }
}

TEST(DeferredMathNormalEncoding, EncodeStaysInUnitSquare) {
    for (const glm::dvec3& n : sphereNormals()) {
        const glm::dvec2 e = encodeNormal(n);
        const glm::vec2 ef = encodeNormalF(glm::vec3(n));
        ASSERT_TRUE(e.x >= 0.0 && e.x <= 1.0 && e.y >= 0.0 && e.y <= 1.0);
        ASSERT_TRUE(ef.x >= 0.0f && ef.x <= 1.0f && ef.y >= 0.0f && ef.y <= 1.0f);
    }
}

TEST(DeferredMathNormalEncoding, EncodeNormalisesAndFallsBack) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Unnormalised input, huge and tiny scales.
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.4, 0.5));
    for (const double s : {1e-300, 1e-30, 3.0, 1e30, 1e300}) {
        EXPECT_LT(angle(decodeNormal(encodeNormal(n * s)), n), 1e-14) << s;
    }
    for (const float s : {1e-30f, 3.0f, 1e30f, 3e38f}) {
        EXPECT_LT(angle(glm::dvec3(decodeNormalF(encodeNormalF(glm::vec3(n) * s))), n), 1e-6) << s;
    }
    // Zero, NaN and Inf vectors: the GBuffer's fallback (0,0,1).
    for (const glm::dvec3 n :
         {glm::dvec3(0.0), glm::dvec3(nan, 0, 1), glm::dvec3(inf, 0, 0), glm::dvec3(0, -inf, 1)}) {
        EXPECT_EQ(encodeNormal(n), glm::dvec2(0.5, 0.5));
        EXPECT_EQ(encodeNormalF(glm::vec3(n)), glm::vec2(0.5f, 0.5f));
    }
}

TEST(DeferredMathNormalEncoding, EveryStoredValueDecodesToAUnitVector) {
    // Corners (the cleared background is (0,0)), edges and a grid over the square, plus values outside it.
    constexpr int kSteps = 256;
    for (int i = -8; i <= kSteps + 8; ++i) {
        for (int j = -8; j <= kSteps + 8; ++j) {
            const glm::dvec2 enc(static_cast<double>(i) / kSteps, static_cast<double>(j) / kSteps);
            const glm::dvec3 n = decodeNormal(enc);
            const glm::vec3 nf = decodeNormalF(glm::vec2(enc));
            ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z))
                << enc.x << " " << enc.y;
            ASSERT_TRUE(std::isfinite(nf.x) && std::isfinite(nf.y) && std::isfinite(nf.z))
                << enc.x << " " << enc.y;
            ASSERT_NEAR(glm::length(n), 1.0, 1e-15) << enc.x << " " << enc.y;
            ASSERT_NEAR(glm::length(nf), 1.0f, 1e-6f) << enc.x << " " << enc.y;
        }
    }
    // The background: onto the rim towards (0,0), i.e. straight back, not NaN.
    const glm::dvec3 bg = decodeNormal({0.0, 0.0});
    EXPECT_NEAR(bg.z, -1.0, 1e-15);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const glm::dvec2 enc : {glm::dvec2(nan, 0.5), glm::dvec2(0.5, inf), glm::dvec2(-inf, nan)}) {
        EXPECT_EQ(decodeNormal(enc), glm::dvec3(0, 0, 1));
        EXPECT_EQ(decodeNormalF(glm::vec2(enc)), glm::vec3(0, 0, 1));
    }
    EXPECT_NEAR(glm::length(decodeNormal({1e300, -1e300})), 1.0, 1e-15);
    EXPECT_NEAR(glm::length(decodeNormalF({3e38f, 3e38f})), 1.0f, 1e-6f);
}

} // namespace
