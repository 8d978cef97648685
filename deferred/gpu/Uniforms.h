// Setting uniforms by name on a program without binding it (GL 4.1 glProgramUniform*). A name the driver
// optimised out is skipped: variants legitimately leave parameters unused.
#pragma once

#include "gpu/Gl.h"
#include "gpu/Program.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>

namespace ppfx::deferred {

inline GLint uniformLocation(const gpu::Program& p, const std::string& name) {
    const gpu::UniformInfo* u = p.uniform(name);
    return u != nullptr ? u->location : -1;
}
inline void setUniform(const gpu::Program& p, const std::string& name, float v) {
    if (GLint l = uniformLocation(p, name); l >= 0) {
        glProgramUniform1f(p.get(), l, v);
    }
}
inline void setUniform(const gpu::Program& p, const std::string& name, int v) {
    if (GLint l = uniformLocation(p, name); l >= 0) {
        glProgramUniform1i(p.get(), l, v);
    }
}
inline void setUniform(const gpu::Program& p, const std::string& name, const glm::vec2& v) {
    if (GLint l = uniformLocation(p, name); l >= 0) {
        glProgramUniform2fv(p.get(), l, 1, glm::value_ptr(v));
    }
}
inline void setUniform(const gpu::Program& p, const std::string& name, const glm::vec3& v) {
    if (GLint l = uniformLocation(p, name); l >= 0) {
        glProgramUniform3fv(p.get(), l, 1, glm::value_ptr(v));
    }
}
inline void setUniform(const gpu::Program& p, const std::string& name, const glm::vec4& v) {
    if (GLint l = uniformLocation(p, name); l >= 0) {
        glProgramUniform4fv(p.get(), l, 1, glm::value_ptr(v));
    }
}
inline void setUniform(const gpu::Program& p, const std::string& name, const glm::mat3& v) {
    if (GLint l = uniformLocation(p, name); l >= 0) {
        glProgramUniformMatrix3fv(p.get(), l, 1, GL_FALSE, glm::value_ptr(v));
    }
}
inline void setUniform(const gpu::Program& p, const std::string& name, const glm::mat4& v) {
    if (GLint l = uniformLocation(p, name); l >= 0) {
        glProgramUniformMatrix4fv(p.get(), l, 1, GL_FALSE, glm::value_ptr(v));
    }
}
// Binds a texture to unit `unit` and points the sampler uniform at it.
inline void bindTexture(const gpu::Program& p, const std::string& name, int unit, GLuint texture) {
    glBindTextureUnit(static_cast<GLuint>(unit), texture);
    setUniform(p, name, unit);
}

} // namespace ppfx::deferred
