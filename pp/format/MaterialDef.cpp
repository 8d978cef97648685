#include "format/MaterialDef.h"

#include <array>
#include <utility>

namespace ppfx::format {

namespace {
struct TypeInfo {
    std::string_view name;
    ParamType type;
    int components;
};
constexpr std::array<TypeInfo, 11> kTypes{{
    {"Float", ParamType::Float, 1},
    {"Float2", ParamType::Float2, 2},
    {"Float3", ParamType::Float3, 3},
    {"Float4", ParamType::Float4, 4},
    {"Integer", ParamType::Integer, 1},
    {"Integer2", ParamType::Integer2, 2},
    {"Integer3", ParamType::Integer3, 3},
    {"Integer4", ParamType::Integer4, 4},
    {"Float3x3", ParamType::Float3x3, 9},
    {"Float4x4", ParamType::Float4x4, 16},
    {"Texture", ParamType::Texture, 0},
}};
} // namespace

const char* paramTypeName(ParamType t) {
    for (const TypeInfo& i : kTypes) {
        if (i.type == t) {
            return i.name.data();
        }
    }
    return "Float";
}

std::optional<ParamType> paramTypeFromName(std::string_view name) {
    for (const TypeInfo& i : kTypes) {
        if (i.name == name) {
            return i.type;
        }
    }
    return std::nullopt;
}

int componentCount(ParamType t) {
    for (const TypeInfo& i : kTypes) {
        if (i.type == t) {
            return i.components;
        }
    }
    return 0;
}

bool isIntegerType(ParamType t) {
    return t == ParamType::Integer || t == ParamType::Integer2 || t == ParamType::Integer3 ||
           t == ParamType::Integer4;
}

const ParameterDef* MaterialDef::find(std::string_view name) const {
    for (const ParameterDef& p : parameters) {
        if (p.name == name) {
            return &p;
        }
    }
    return nullptr;
}

int MaterialDef::arrayLength(std::string_view baseName) const {
    int n = 0;
    while (find(std::string(baseName) + "[" + std::to_string(n) + "]") != nullptr) {
        ++n;
    }
    return n;
}

} // namespace ppfx::format
