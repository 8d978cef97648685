// Preprocess stage of shaders: #include expansion with a line map, #version handling and injected defines.
// The result is one GLSL string without #line directives and a table from each of its lines to the file and
// line it came from. Driver messages are mapped through that table by the line number alone: Mesa reports
// semantic errors (an undeclared name, a type mismatch) with source-string number 0 whatever "#line L S" said
// (its parser's location rule drops S), so a "#line" map put an include's faults at the main file's lines.
#pragma once

#include "base/Diagnostic.h"
#include "format/SearchPaths.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::shader {

enum class Stage { Vertex, Fragment };

// Where one line of the preprocessed code came from: files[file], line `line` (1-based); file -1 for a line
// the runtime wrote (the head, the epilogue's defines, generated fusion code).
struct LineOrigin {
    int file = -1;
    int line = 0;
};

struct ShaderSource {
    Stage stage = Stage::Fragment;
    std::string code;               // what the GL compiler gets
    std::vector<std::string> files; // every file expanded, in order of first expansion (0 = the main file)
    std::vector<LineOrigin> lines;  // line n of code (1-based) came from lines[n - 1]
    std::vector<std::pair<std::string, std::string>> defines;
    // With an epilogue: the name of the shader's one vec4 output, which the epilogue post-processes; empty
    // when the shader has none or several, and then the epilogue was not added.
    std::string wrappedOutput;

    // The original file, line and column of a position in code (a driver's line and column). A line the
    // runtime wrote, or one past the end, is the main file as a whole (line 0).
    SourceLocation locate(int line, int column) const;
};

inline constexpr int kMaxIncludeDepth = 32;

// Reads path and expands includes. The file must not declare #version other than "#version 450 [core]": the
// runtime writes "#version 450 core", then one #define per entry of defines, then PPFX_VERTEX or
// PPFX_FRAGMENT. Errors: PPS001 include not found, PPS002 include cycle, PPS003 depth above kMaxIncludeDepth,
// PPS007 malformed #include, PPS010 unsupported #version, PPS011 shader file unreadable.
//
// epilogue (a shader file name resolved in the shader roots, e.g. "common/epilogue.glsl"), if not empty: the
// file's main is renamed ppfx_pass_main by a #define in the head, and the epilogue, appended after
// "#undef main" and "#define PPFX_OUTPUT <the shader's vec4 output>", defines the real main. This is how the
// runtime applies its output rule to every pass without the effect's cooperation. A shader without exactly
// one vec4 output is left as it is (wrappedOutput stays empty).
std::optional<ShaderSource> preprocessShader(const std::string& path, Stage stage,
                                             const std::vector<std::pair<std::string, std::string>>& defines,
                                             const format::SearchPaths& paths, Diagnostics& diags,
                                             const SourceLocation& requestedFrom = {},
                                             const std::string& epilogue = {});

// Same, from text already in memory (tests, the built-in vertex shader).
std::optional<ShaderSource>
preprocessShaderText(const std::string& path, const std::string& text, Stage stage,
                     const std::vector<std::pair<std::string, std::string>>& defines,
                     const format::SearchPaths& paths, Diagnostics& diags, const std::string& epilogue = {});

// One translation unit from several texts expanded in order by one expander, so that a #pragma once file
// included by several of them appears once (the fused programs of shader/PassFusion.h). Each part is expanded
// as a file of its own (its includes resolved from its folder, then the shader roots); the head is "#version
// 450 core" and the stage's PPFX_VERTEX or PPFX_FRAGMENT. files() lists every part and include.
struct SourcePart {
    std::string path; // a file, or a name in angle brackets for generated text
    std::string text;
};
std::optional<ShaderSource> preprocessParts(const std::vector<SourcePart>& parts, Stage stage,
                                            const format::SearchPaths& paths, Diagnostics& diags);

// The names of the global "out vec4 NAME;" declarations of preprocessed code (comments ignored), each once.
std::vector<std::string> vec4Outputs(const std::string& code);

} // namespace ppfx::shader
