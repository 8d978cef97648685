#include "gpu/Program.h"

#include "gpu/ShaderLogMap.h"

#include <sstream>
#include <vector>

namespace ppfx::gpu {

namespace {

std::string infoLog(GLuint object, bool program) {
    GLint len = 0;
    program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &len)
            : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &len);
    if (len <= 1) {
        return {};
    }
    std::string log(static_cast<std::size_t>(len), '\0');
    program ? glGetProgramInfoLog(object, len, nullptr, log.data())
            : glGetShaderInfoLog(object, len, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

std::optional<ShaderHandle> compile(const shader::ShaderSource& src, Diagnostics& diags) {
    ShaderHandle sh(
        glCreateShader(src.stage == shader::Stage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER));
    const char* text = src.code.c_str();
    glShaderSource(sh.get(), 1, &text, nullptr);
    glCompileShader(sh.get());
    GLint ok = GL_FALSE;
    glGetShaderiv(sh.get(), GL_COMPILE_STATUS, &ok);
    const std::string log = infoLog(sh.get(), false);
    if (ok != GL_TRUE) {
        const std::size_t before = diags.errorCount();
        mapShaderLog(log, src, "PPS004", Severity::Error, diags);
        if (diags.errorCount() == before) {
            diags.error("PPS004", SourceLocation{src.files.empty() ? "" : src.files[0], 0, 0},
                        "shader failed to compile" + (log.empty() ? std::string() : ": " + log));
        }
        return std::nullopt;
    }
    if (!log.empty()) {
        mapShaderLog(log, src, "PPS005", Severity::Warning, diags);
    }
    return sh;
}

} // namespace

bool isSamplerType(GLenum t) {
    switch (t) {
    case GL_SAMPLER_1D:
    case GL_SAMPLER_2D:
    case GL_SAMPLER_3D:
    case GL_SAMPLER_CUBE:
    case GL_SAMPLER_2D_RECT:
    case GL_SAMPLER_2D_ARRAY:
    case GL_SAMPLER_2D_SHADOW:
    case GL_INT_SAMPLER_2D:
    case GL_UNSIGNED_INT_SAMPLER_2D:
    case GL_SAMPLER_BUFFER:
        return true;
    default:
        return false;
    }
}

bool isRectSampler(GLenum t) {
    return t == GL_SAMPLER_2D_RECT;
}

const char* glslTypeName(GLenum t) {
    switch (t) {
    case GL_FLOAT:
        return "float";
    case GL_FLOAT_VEC2:
        return "vec2";
    case GL_FLOAT_VEC3:
        return "vec3";
    case GL_FLOAT_VEC4:
        return "vec4";
    case GL_INT:
        return "int";
    case GL_INT_VEC2:
        return "ivec2";
    case GL_INT_VEC3:
        return "ivec3";
    case GL_INT_VEC4:
        return "ivec4";
    case GL_BOOL:
        return "bool";
    case GL_FLOAT_MAT3:
        return "mat3";
    case GL_FLOAT_MAT4:
        return "mat4";
    case GL_SAMPLER_2D:
        return "sampler2D";
    case GL_SAMPLER_2D_RECT:
        return "sampler2DRect";
    case GL_SAMPLER_3D:
        return "sampler3D";
    case GL_SAMPLER_CUBE:
        return "samplerCube";
    default:
        return "other";
    }
}

std::optional<Program> Program::build(const shader::ShaderSource& vertex,
                                      const shader::ShaderSource& fragment, Diagnostics& diags) {
    std::optional<ShaderHandle> vs = compile(vertex, diags);
    std::optional<ShaderHandle> fs = compile(fragment, diags);
    if (!vs || !fs) {
        return std::nullopt;
    }
    Program p;
    p.program_ = ProgramHandle(glCreateProgram());
    glAttachShader(p.program_.get(), vs->get());
    glAttachShader(p.program_.get(), fs->get());
    glLinkProgram(p.program_.get());
    glDetachShader(p.program_.get(), vs->get());
    glDetachShader(p.program_.get(), fs->get());
    GLint ok = GL_FALSE;
    glGetProgramiv(p.program_.get(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        diags.error("PPS006", SourceLocation{fragment.files.empty() ? "" : fragment.files[0], 0, 0},
                    "shader program failed to link: " + infoLog(p.program_.get(), true));
        return std::nullopt;
    }
    GLint count = 0;
    glGetProgramiv(p.program_.get(), GL_ACTIVE_UNIFORMS, &count);
    std::vector<char> nameBuf(512);
    for (GLint i = 0; i < count; ++i) {
        GLsizei len = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(p.program_.get(), static_cast<GLuint>(i), static_cast<GLsizei>(nameBuf.size()),
                           &len, &size, &type, nameBuf.data());
        std::string name(nameBuf.data(), static_cast<std::size_t>(len));
        const bool isArray = name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0;
        const std::string base = isArray ? name.substr(0, name.size() - 3) : name;
        if (isArray || size > 1) {
            for (GLint e = 0; e < size; ++e) {
                const std::string en = base + "[" + std::to_string(e) + "]";
                const GLint loc = glGetUniformLocation(p.program_.get(), en.c_str());
                if (loc >= 0) {
                    p.uniforms_[en] = UniformInfo{loc, type, 1};
                }
            }
            p.uniforms_[base] = UniformInfo{glGetUniformLocation(p.program_.get(), base.c_str()), type, size};
        } else {
            p.uniforms_[name] = UniformInfo{glGetUniformLocation(p.program_.get(), name.c_str()), type, size};
        }
    }
    return p;
}

const UniformInfo* Program::uniform(const std::string& name) const {
    auto it = uniforms_.find(name);
    return it == uniforms_.end() ? nullptr : &it->second;
}

} // namespace ppfx::gpu
