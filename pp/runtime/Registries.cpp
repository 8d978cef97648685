#include "runtime/Registries.h"

namespace ppfx::runtime {

int ControllerScope::setAll(const std::string& name, const std::vector<double>& values) const {
    int n = 0;
    for (ParameterBlock* p : passes) {
        if (p->has(name)) {
            p->setFloats(name, values);
            ++n;
        }
    }
    return n;
}

void ControllerScope::setPass(std::size_t i, const std::string& name,
                              const std::vector<double>& values) const {
    if (i < passes.size() && passes[i]->has(name)) {
        passes[i]->setFloats(name, values);
    }
}

void ControllerScope::setScale(std::size_t i, double sx, double sy) const {
    if (i < passes.size()) {
        // Whichever spelling the material uses; ScaleX when it uses none.
        passes[i]->setFloats(passes[i]->has("fScaleX") && !passes[i]->has("ScaleX") ? "fScaleX" : "ScaleX",
                             {sx});
        passes[i]->setFloats(passes[i]->has("fScaleY") && !passes[i]->has("ScaleY") ? "fScaleY" : "ScaleY",
                             {sy});
    }
}

void PassClassRegistry::add(PassClassInfo info) {
    // Every controller has the base class's EffectWeight (SNMPostProcess): 1 on all passes but the last.
    bool hasWeight = false;
    for (const AttributeDef& a : info.attributes) {
        hasWeight = hasWeight || a.name == "EffectWeight";
    }
    if (!hasWeight) {
        info.attributes.push_back({"EffectWeight",
                                   format::ParamType::Float,
                                   {1.0},
                                   "weight of the chain's last pass; every other pass gets 1"});
    }
    std::string key = info.name;
    classes_[key] = std::move(info);
}

const PassClassInfo* PassClassRegistry::find(std::string_view name) const {
    auto it = classes_.find(name);
    return it == classes_.end() ? nullptr : &it->second;
}

std::vector<std::string> PassClassRegistry::names() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : classes_) {
        out.push_back(k);
    }
    return out;
}

void TextureGeneratorRegistry::add(TextureGeneratorInfo info) {
    std::string key = info.name;
    generators_[key] = std::move(info);
}

const TextureGeneratorInfo* TextureGeneratorRegistry::find(std::string_view name) const {
    auto it = generators_.find(name);
    return it == generators_.end() ? nullptr : &it->second;
}

std::vector<std::string> TextureGeneratorRegistry::names() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : generators_) {
        out.push_back(k);
    }
    return out;
}

} // namespace ppfx::runtime
