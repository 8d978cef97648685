// The immutable definition of a .mat material: typed parameters and the shader reference, as parsed. Runtime
// instances copy the values they change (two passes naming one material never share parameters).
#pragma once

#include "base/Diagnostic.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::format {

enum class ParamType {
    Float,
    Float2,
    Float3,
    Float4,
    Integer,
    Integer2,
    Integer3,
    Integer4,
    Float3x3,
    Float4x4,
    Texture,
};

const char* paramTypeName(ParamType t); // the element name: "Float2", ...
std::optional<ParamType> paramTypeFromName(std::string_view name);
int componentCount(ParamType t); // 1..16; 0 for Texture
bool isIntegerType(ParamType t);

enum class Filter { Linear, Nearest };
enum class Wrap { Clamp, Repeat, Mirror };

// Where a texture parameter's pixels come from: an image file, or a procedural generator of the project
// (registry key + arguments, e.g. Create="OldFilmBlips" Size="128").
struct TextureSource {
    std::string file;                        // resolved path; empty for generated textures and runtime inputs
    std::string generator;                   // Create="..." name
    std::map<std::string, std::string> args; // the generator's other attributes
    Filter filter = Filter::Linear;
    Wrap wrap = Wrap::Clamp;
};

struct ParameterDef {
    std::string name;     // full spelling, e.g. "PixelKernel[3]"
    std::string baseName; // "PixelKernel"
    int index = -1;       // 3; -1 when not an array element
    ParamType type = ParamType::Float;
    std::vector<double> values; // componentCount(type) numbers; matrices row by row as written
    TextureSource texture;      // for Texture parameters
    SourceLocation location;
    // Optional annotations for editors (the viewer's widgets): Min="0" Max="1" Step="0.01" on the element.
    // They do not clamp what the chain computes with.
    std::optional<double> minValue;
    std::optional<double> maxValue;
    std::optional<double> step;
};

struct ShaderRef {
    std::string fragment; // resolved path of the fragment shader (required)
    std::string vertex;   // resolved path of a custom vertex shader, empty for the built-in one
    std::vector<std::pair<std::string, std::string>> defines; // injected after #version, in this order
    SourceLocation location;
};

struct MaterialDef {
    std::string path;
    ShaderRef shader;
    std::vector<ParameterDef> parameters; // in document order

    [[nodiscard]] const ParameterDef* find(std::string_view name) const;
    // Number of contiguous array elements name[0], name[1], ... present.
    [[nodiscard]] int arrayLength(std::string_view baseName) const;
};

} // namespace ppfx::format
