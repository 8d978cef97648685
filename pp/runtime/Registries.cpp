#include "runtime/Registries.h"

namespace ppfx::runtime {

void PassClassRegistry::add(PassClassInfo info) {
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
