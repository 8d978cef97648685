// Move-only owners of GL object names. One template, one deleter per object kind: no GL name is ever created
// without an owner, and none outlives its context by accident (the context must outlive its objects).
#pragma once

#include "gpu/Gl.h"

#include <utility>

namespace ppfx::gpu {

template <void (*Delete)(GLuint)>
class GlObject {
public:
    GlObject() = default;
    explicit GlObject(GLuint name) : name_(name) {}
    ~GlObject() { reset(); }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;
    GlObject(GlObject&& o) noexcept : name_(std::exchange(o.name_, 0)) {}
    GlObject& operator=(GlObject&& o) noexcept {
        if (this != &o) {
            reset();
            name_ = std::exchange(o.name_, 0);
        }
        return *this;
    }
    [[nodiscard]] GLuint get() const { return name_; }
    explicit operator bool() const { return name_ != 0; }
    void reset() {
        if (name_ != 0) {
            Delete(name_);
            name_ = 0;
        }
    }

private:
    GLuint name_ = 0;
};

namespace detail {
inline void deleteTexture(GLuint n) {
    glDeleteTextures(1, &n);
}
inline void deleteFramebuffer(GLuint n) {
    glDeleteFramebuffers(1, &n);
}
inline void deleteBuffer(GLuint n) {
    glDeleteBuffers(1, &n);
}
inline void deleteVertexArray(GLuint n) {
    glDeleteVertexArrays(1, &n);
}
inline void deleteQuery(GLuint n) {
    glDeleteQueries(1, &n);
}
inline void deleteShader(GLuint n) {
    glDeleteShader(n);
}
inline void deleteProgram(GLuint n) {
    glDeleteProgram(n);
}
inline void deleteSampler(GLuint n) {
    glDeleteSamplers(1, &n);
}
} // namespace detail

using TextureHandle = GlObject<detail::deleteTexture>;
using FramebufferHandle = GlObject<detail::deleteFramebuffer>;
using BufferHandle = GlObject<detail::deleteBuffer>;
using VertexArrayHandle = GlObject<detail::deleteVertexArray>;
using QueryHandle = GlObject<detail::deleteQuery>;
using ShaderHandle = GlObject<detail::deleteShader>;
using ProgramHandle = GlObject<detail::deleteProgram>;
using SamplerHandle = GlObject<detail::deleteSampler>;

inline TextureHandle createTexture(GLenum target) {
    GLuint n = 0;
    glCreateTextures(target, 1, &n);
    return TextureHandle(n);
}
inline FramebufferHandle createFramebuffer() {
    GLuint n = 0;
    glCreateFramebuffers(1, &n);
    return FramebufferHandle(n);
}
inline VertexArrayHandle createVertexArray() {
    GLuint n = 0;
    glCreateVertexArrays(1, &n);
    return VertexArrayHandle(n);
}
inline QueryHandle createQuery(GLenum target) {
    GLuint n = 0;
    glCreateQueries(target, 1, &n);
    return QueryHandle(n);
}
inline SamplerHandle createSampler() {
    GLuint n = 0;
    glCreateSamplers(1, &n);
    return SamplerHandle(n);
}

} // namespace ppfx::gpu
