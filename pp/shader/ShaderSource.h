// Preprocess stage of shaders: #include expansion with a line map, #version handling and injected defines.
// The result is one GLSL string whose "#line L S" directives let compiler logs point back at the original
// files: source-string number S indexes files().
#pragma once

#include "base/Diagnostic.h"
#include "format/SearchPaths.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::shader {

enum class Stage { Vertex, Fragment };

struct ShaderSource {
    Stage stage = Stage::Fragment;
    std::string code;               // what the GL compiler gets
    std::vector<std::string> files; // source-string number -> file path (0 = the main file)
    std::vector<std::pair<std::string, std::string>> defines;
};

inline constexpr int kMaxIncludeDepth = 32;

// Reads path and expands includes. The file must not declare #version other than "#version 450 [core]": the
// runtime writes "#version 450 core", then one #define per entry of defines, then PPFX_VERTEX or
// PPFX_FRAGMENT. Errors: PPS001 include not found, PPS002 include cycle, PPS003 depth above kMaxIncludeDepth,
// PPS007 malformed #include, PPS010 unsupported #version, PPS011 shader file unreadable.
std::optional<ShaderSource> preprocessShader(const std::string& path, Stage stage,
                                             const std::vector<std::pair<std::string, std::string>>& defines,
                                             const format::SearchPaths& paths, Diagnostics& diags,
                                             const SourceLocation& requestedFrom = {});

// Same, from text already in memory (tests, the built-in vertex shader).
std::optional<ShaderSource>
preprocessShaderText(const std::string& path, const std::string& text, Stage stage,
                     const std::vector<std::pair<std::string, std::string>>& defines,
                     const format::SearchPaths& paths, Diagnostics& diags);

} // namespace ppfx::shader
