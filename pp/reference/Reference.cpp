#include "reference/Reference.h"

namespace ppfx::reference {

void ReferenceRegistry::add(const std::string& material, ReferenceFunction f) {
    functions_[material] = std::move(f);
}

const ReferenceFunction* ReferenceRegistry::find(const std::string& material) const {
    auto it = functions_.find(material);
    return it == functions_.end() ? nullptr : &it->second;
}

std::vector<std::string> ReferenceRegistry::names() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : functions_) {
        out.push_back(k);
    }
    return out;
}

void registerBuiltinReferences(ReferenceRegistry& registry) {
    registerColorReferences(registry);
    registerBlurReferences(registry);
    registerPixelColorReferences(registry);
    registerKernelWarpReferences(registry);
}

double param(const ReferenceInputs& in, const std::string& name, double fallback) {
    return in.params != nullptr ? in.params->scalar(name, fallback) : fallback;
}

std::vector<double> paramVec(const ReferenceInputs& in, const std::string& name,
                             std::vector<double> fallback) {
    if (in.params != nullptr) {
        if (const runtime::ParamValue* v = in.params->find(name)) {
            return v->values;
        }
    }
    return fallback;
}

RefImage forEachPixel(int w, int h, const std::function<Rgba(int, int, double, double)>& f) {
    RefImage out = RefImage::make(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            out.at(x, y) = f(x, y, (x + 0.5) / w, (y + 0.5) / h);
        }
    }
    return out;
}

} // namespace ppfx::reference
