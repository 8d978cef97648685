// Compile and reflect stage of shaders: preprocessed sources -> linked GL program, with the driver's log
// mapped back to the original files and lines, and the active uniforms listed by name (the runtime binds by
// name).
#pragma once

#include "base/Diagnostic.h"
#include "gpu/GlObject.h"
#include "gpu/ShaderLogMap.h"
#include "shader/ShaderSource.h"

#include <map>
#include <optional>
#include <string>

namespace ppfx::gpu {

struct UniformInfo {
    GLint location = -1;
    GLenum type = 0; // GL_FLOAT_VEC2, GL_SAMPLER_2D, GL_SAMPLER_2D_RECT, ...
    GLint size = 1;  // array length
};

class Program {
public:
    // Reports PPS004 (compile error), PPS005 (compile warning), PPS006 (link error).
    static std::optional<Program> build(const shader::ShaderSource& vertex,
                                        const shader::ShaderSource& fragment, Diagnostics& diags);

    [[nodiscard]] GLuint get() const { return program_.get(); }
    // Active uniforms by their name; array elements are listed as "Name[i]" for every i.
    [[nodiscard]] const std::map<std::string, UniformInfo>& uniforms() const { return uniforms_; }
    [[nodiscard]] const UniformInfo* uniform(const std::string& name) const;

private:
    ProgramHandle program_;
    std::map<std::string, UniformInfo> uniforms_;
};

bool isSamplerType(GLenum type);
bool isRectSampler(GLenum type);
const char* glslTypeName(GLenum type);

} // namespace ppfx::gpu
