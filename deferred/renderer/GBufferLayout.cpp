#include "renderer/GBufferLayout.h"

namespace ppfx::deferred {

std::optional<GBufferPrecision> gbufferPrecisionFromName(std::string_view name) {
    if (name == "FP16") {
        return GBufferPrecision::Half;
    }
    if (name == "FP32") {
        return GBufferPrecision::Float;
    }
    return std::nullopt;
}

const char* gbufferPrecisionName(GBufferPrecision p) {
    return p == GBufferPrecision::Half ? "FP16" : "FP32";
}

const std::vector<GBufferView>& gbufferViews() {
    static const std::vector<GBufferView> views = {
        {"Albedo", 0, 0, 3, "RT0.rgb: DiffuseMap.rgb * DiffuseColor.rgb, linear"},
        {"AO", 0, 3, 1, "RT0.a: ambient occlusion (static map, or HBAO/HDAO)"},
        {"Normals", 1, 0, 2, "RT1.rg: view-space normal, two-component encoding"},
        {"Depth", 1, 2, 1, "RT1.b: linear view depth [0, far]; 0 for the background"},
        {"SpecularColor", 2, 0, 3, "RT2.rgb: SpecularMap.rgb * SpecularColor.rgb"},
        {"SpecularExponent", 2, 3, 1, "RT2.a: SpecularMap.a * SpecularExponent"},
        {"SelfIllumination", 3, 0, 3, "RT3.rgb: emissive and light maps"},
        {"Glow", 3, 3, 1, "RT3.a: glow factor"},
    };
    return views;
}

const GBufferView* findGBufferView(std::string_view name) {
    for (const GBufferView& v : gbufferViews()) {
        if (v.name == name) {
            return &v;
        }
    }
    return nullptr;
}

std::size_t gbufferBytes(int width, int height, GBufferPrecision precision) {
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    const std::size_t colour = precision == GBufferPrecision::Half ? 8 : 16; // RGBA16F or RGBA32F
    return pixels * (4 * colour + 4);                                        // + D24S8
}

} // namespace ppfx::deferred
