// The GBuffer's two-channel view-space normal encoding (RT1.rg), as float64 reference and as the float32
// arithmetic the GLSL performs.
//
// Decision: we keep the seed's spheremap transform (Lambert azimuthal equal-area projection,
// enc = n.xy / sqrt(8 n.z + 8) + 0.5) rather than switching to octahedral. The spec's GBuffer table names it,
// every pass of the seed decodes with it, and for every normal the seed could encode our decode gives the
// seed's result. Its two defects are repaired instead:
//  - Encode divides by sqrt(8 n.z + 8), which is 0 at n.z = -1 (Inf/NaN in RT1) and, in float, already when
//    n.z rounds to -1 while n.xy is not 0 (the direction becomes garbage). For n.z < 0 we compute the same
//    point as direction(n.xy) * sqrt((1 - n.z) / 8), well conditioned there (1 - n.z is near 2); n.z = -1
//    exactly, with no direction, goes to the rim point (1, 0.5), which decodes to (0, 0, -1). A merely
//    guarded denominator would send it to (0.5, 0.5), the front pole. For n.z >= 0 the seed's formula is the
//    well conditioned one (1 - n.z cancels near the front pole), so it stays.
//  - Decode takes sqrt(1 - f/4) with f = |enc * 4 - 2|^2 up to 8 for enc in [0,1]^2: NaN for the cleared
//    background (0,0) and for anything outside the disc. Input is clamped to [0,1]^2 (so enc * 4 cannot
//    overflow) and points outside the disc are pulled onto its rim (f = 4, the back pole's circle), so every
//    input decodes to a unit vector; non-finite input decodes to (0, 0, 1), the GBuffer's fallback for NaN.
// The price of the spheremap is precision at the back pole: the projection's radius has zero derivative
// there, so a storage error e in enc becomes an angular error of up to 4 sqrt(e) (3.3 degrees in FP16, see
// the tests). Normals facing away from the viewer are rare in view space (flipped two-sided draws, strong
// normal maps) and are never lit from the front, so this is accepted; on the front hemisphere the error
// stays below 8 e (FP16: 0.1 degrees).
//
// GLSL to mirror (encodeNormalF / decodeNormalF do exactly this, in this order):
//   vec2 encode(vec3 n) {                       // n is normalised, NaN already replaced by (0,0,1)
//       if (n.z >= 0.0) return n.xy / sqrt(8.0 * n.z + 8.0) + 0.5;
//       float s = length(n.xy);
//       float r = sqrt((1.0 - n.z) * 0.125);
//       return (s > 0.0 ? n.xy * (r / s) : vec2(r, 0.0)) + 0.5;
//   }
//   vec3 decode(vec2 enc) {
//       vec2 f2 = clamp(enc, 0.0, 1.0) * 4.0 - 2.0;
//       float f = dot(f2, f2);
//       if (f > 4.0) { f2 *= 2.0 / sqrt(f); f = 4.0; }
//       float g = sqrt(max(1.0 - f * 0.25, 0.0));
//       return vec3(f2 * g, 1.0 - f * 0.5);
//   }
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace ppfx::deferred {

// Any vector is accepted: it is normalised first (scale-safe, so 1e30 or 1e-30 components work); a
// zero-length or non-finite vector encodes as (0, 0, 1), as the GBuffer's NaN guard does. The result lies in
// [0,1]^2.
glm::dvec2 encodeNormal(glm::dvec3 n);
// Any input: finite, unit-length output. Points outside the encoding's disc (including the cleared background
// (0,0)) decode onto its rim, i.e. to a normal with n.z = -1 pointing straight away from the viewer.
glm::dvec3 decodeNormal(glm::dvec2 enc);

// The same in float32 operations, mirroring the GLSL above, so tests can bound what FP32/FP16 storage costs.
glm::vec2 encodeNormalF(glm::vec3 n);
glm::vec3 decodeNormalF(glm::vec2 enc);

} // namespace ppfx::deferred
