#include "runtime/ParameterBlock.h"

namespace ppfx::runtime {

ParameterBlock ParameterBlock::fromMaterial(const format::MaterialDef& def) {
    ParameterBlock b;
    for (const format::ParameterDef& p : def.parameters) {
        b.values_[p.name] = ParamValue{p.type, p.values, p.texture, p.location};
    }
    return b;
}

const ParamValue* ParameterBlock::find(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? nullptr : &it->second;
}

bool ParameterBlock::set(const std::string& name, const ParamValue& value, std::string& problem) {
    auto it = values_.find(name);
    if (it != values_.end() && it->second.type != value.type) {
        problem = "'" + name + "' is a " + format::paramTypeName(it->second.type) +
                  " in the material, not a " + format::paramTypeName(value.type);
        return false;
    }
    values_[name] = value;
    return true;
}

void ParameterBlock::setFloats(const std::string& name, std::vector<double> values) {
    auto it = values_.find(name);
    if (it != values_.end()) {
        it->second.values = std::move(values);
        if (pushing_ >= 0) {
            it->second.pushedBy = pushing_;
        }
        return;
    }
    static constexpr format::ParamType kTypes[] = {format::ParamType::Float, format::ParamType::Float2,
                                                   format::ParamType::Float3, format::ParamType::Float4};
    const std::size_t n = values.size();
    ParamValue v;
    v.type = n >= 1 && n <= 4 ? kTypes[n - 1] : format::ParamType::Float4x4;
    v.values = std::move(values);
    v.pushedBy = pushing_;
    values_[name] = std::move(v);
}

double ParameterBlock::scalar(const std::string& name, double fallback) const {
    const ParamValue* v = find(name);
    return v != nullptr && !v->values.empty() ? v->values[0] : fallback;
}

} // namespace ppfx::runtime
