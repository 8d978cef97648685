// The uniforms a preprocessed shader declares, read from its text without a GPU (`ppfx check` on a machine
// without one, and before a chain is compiled): the branches of its preprocessor conditionals are followed
// as the compiler would, with the material's defines, the stage macro and every #define on the way, so a
// uniform inside "#ifdef BLOOM" counts only when BLOOM is defined.
#pragma once

#include "shader/Conditionals.h"
#include "shader/ShaderSource.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ppfx::shader {

struct UniformDecl {
    std::string name;
    std::string type;  // the GLSL type word: float, vec2, sampler2D, ...
    int arraySize = 0; // 0: not an array; -1: an array whose size is no constant the scan can evaluate
    int line = 0;      // position of the name in ShaderSource::code (1-based), for ShaderSource::locate
    int column = 0;
    bool certain = true; // false inside a conditional whose expression the scan could not evaluate
    bool used = true;    // the name appears in the code taken beyond its declarations (GL drops it if not)
};

// Declarations at global scope ("[layout(...)] uniform [precision] TYPE NAME[N], NAME2;"), each name once,
// in order. Uniform blocks are skipped (ppfx sets no block).
std::vector<UniformDecl> declaredUniforms(const ShaderSource& source);

} // namespace ppfx::shader
