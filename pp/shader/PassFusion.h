// Fusion of consecutive passes into one program (docs/performance.md, "Fusion"): a pass that reads its
// SourceColor only at its own pixel can run inside the program of the pass before it, on that pass's value
// in a register, instead of reading it back from a render target. For a chain of per-pixel colour passes this
// saves a full-screen write and read per pass, which on llvmpipe is most of their cost.
//
// Two halves, both on text and without a GPU: the analysis decides which shaders qualify (conservatively: any
// use of SourceColor other than the recognised per-pixel reads disqualifies), and the builder writes the one
// fragment shader of a group: each pass's file with its file-scope names prefixed, its main renamed, its
// per-pixel reads replaced by the previous stage's value, and a generated main that runs the stages in order,
// storing each intermediate value as its render target would have (so fused and unfused results agree).
#pragma once

#include "base/Diagnostic.h"
#include "format/SearchPaths.h"
#include "shader/ShaderSource.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ppfx::shader {

struct FusionTraits {
    // May run on the previous stage's value: SourceColor is read only at this fragment's pixel.
    bool perPixelSource = false;
    // May be part of a fused program at all (no discard, at most one vec4 output of its own).
    bool fusable = false;
    std::string reason;               // why not, when either is false (for ppfx explain)
    std::vector<std::string> globals; // the names the main file declares at file scope
};

// The text without its comments: each becomes one space and the newlines it spanned (so lines stay).
std::string stripComments(const std::string& text);

// The names a shader file declares at file scope (functions, uniforms, globals, constants, structs), without
// expanding includes. Input is comment-free text (stripComments).
std::vector<std::string> fileScopeNames(const std::string& plain);

// Analyses the main file of a pass's fragment shader (its own text, includes not expanded).
FusionTraits analyseFusion(const std::string& text);

// Replaces the per-pixel reads of SourceColor in comment-free text by `value`; returns the count.
int replacePixelReads(std::string& plain, const std::string& value);

// How a stage's value is stored between passes, as its render target would store it.
enum class StageStore {
    Float32,   // RGBA32F: kept
    Half,      // RGBA16F: rounded to half
    Unorm8,    // RGBA8: clamped to [0, 1] and rounded to 1/255
    Unorm8Rgb, // RGBA8 of an R8G8B8 chain: as Unorm8, alpha 1 (those targets never write alpha)
};

struct FusionStage {
    std::string fragmentPath; // the pass's fragment shader file
    std::vector<std::pair<std::string, std::string>> defines;
    StageStore store = StageStore::Float32; // for every stage but the last
};

// The prefix of stage k's file-scope names in a fused program ("ppfx_f2_" for k = 2): the runtime finds a
// pass's uniforms under it.
std::string fusedPrefix(std::size_t stage);

// Per-stage uniforms of the generated main (the output rule of each intermediate value): limit, dither
// amplitude and salt of stage k, as the step the stage would have been.
std::string stageLimitUniform(std::size_t stage);
std::string stageDitherUniform(std::size_t stage);
std::string stageSaltUniform(std::size_t stage);

// Builds the fused fragment shader of stages (at least two). Errors: those of preprocessShader, and PPS012
// when a stage does not qualify (the analysis, or a stage output the builder cannot find).
std::optional<ShaderSource> buildFusedShader(const std::vector<FusionStage>& stages,
                                             const format::SearchPaths& paths, Diagnostics& diags);

} // namespace ppfx::shader
