// The GBuffer exactly as the seed's table 2.1: four colour targets plus depth/stencil (RT1.a is unused
// there). One description, used by the GBuffer pass, the passes that read it, GBufferDebug's views and `ppfx
// explain`'s memory report.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ppfx::deferred {

// FP16 by default (the seed's), FP32 on request: fp16 linear depth has an 11-bit mantissa (about 0.5 units at
// depth 1000), which shows as banding in AO, EdgeAA and fog far away.
enum class GBufferPrecision { Half, Float };

std::optional<GBufferPrecision> gbufferPrecisionFromName(std::string_view name); // "FP16" or "FP32"
const char* gbufferPrecisionName(GBufferPrecision p);

// A debug view of GBufferDebug: the name users type, and the channels it shows.
struct GBufferView {
    std::string name;
    int target;
    int firstComponent;
    int componentCount;
    std::string meaning;
};

// The eight views of the seed (Albedo, AO, Normals, Depth, SpecularColor, SpecularExponent, SelfIllumination,
// Glow), in the table's order.
const std::vector<GBufferView>& gbufferViews();
const GBufferView* findGBufferView(std::string_view name);

// Bytes of the four colour targets plus a D24S8 depth/stencil buffer at this size.
std::size_t gbufferBytes(int width, int height, GBufferPrecision precision);

} // namespace ppfx::deferred
