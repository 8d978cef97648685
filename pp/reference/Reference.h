// Float64 CPU references of the effect materials, written from the formulas (pixellight-behaviour §3.3 and
// our documented fixes), never by translating the GLSL. Tests and the accuracy report compare the GPU against
// them.
#pragma once

#include "base/Diagnostic.h"
#include "reference/RefImage.h"
#include "runtime/ParameterBlock.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ppfx::reference {

struct ReferenceInputs {
    const RefImage* source = nullptr;                // SourceColor in the pass's working space
    const RefImage* scene = nullptr;                 // SceneColor
    const runtime::ParameterBlock* params = nullptr; // after the special class's update for this frame
    std::map<std::string, RefImage> textures;        // the material's own textures, by parameter name
    int width = 0;                                   // target size
    int height = 0;
};

using ReferenceFunction = std::function<RefImage(const ReferenceInputs&)>;

// Material name (file stem) -> reference. Passed explicitly, like the other registries.
class ReferenceRegistry {
public:
    void add(const std::string& material, ReferenceFunction f);
    [[nodiscard]] const ReferenceFunction* find(const std::string& material) const;
    [[nodiscard]] std::vector<std::string> names() const;

private:
    std::map<std::string, ReferenceFunction> functions_;
};

// The references of the shipped materials: every family below.
void registerBuiltinReferences(ReferenceRegistry& registry);
void registerColorReferences(ReferenceRegistry& registry);       // ColorReferences.cpp: the first five
void registerBlurReferences(ReferenceRegistry& registry);        // BlurReferences.cpp: filters, bloom, tone map
void registerPixelColorReferences(ReferenceRegistry& registry);  // PixelColorReferences.cpp: per-pixel colour
void registerKernelWarpReferences(ReferenceRegistry& registry);  // KernelWarpReferences.cpp: kernels, warps, ASCII

// Parameter access with the material's defaults as fallbacks.
double param(const ReferenceInputs& in, const std::string& name, double fallback);
std::vector<double> paramVec(const ReferenceInputs& in, const std::string& name,
                             std::vector<double> fallback);

// Applies f to every target pixel: f(x, y, u, v) with (u, v) the normalized centre of that pixel.
RefImage forEachPixel(int w, int h, const std::function<Rgba(int, int, double, double)>& f);

} // namespace ppfx::reference
