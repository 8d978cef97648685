#include "gpu/RenderTarget.h"

namespace ppfx::deferred {

RenderTarget RenderTarget::create(int width, int height, GLenum internalFormat, GLuint depthStencil,
                                  bool linearFilter) {
    RenderTarget t;
    t.width = width;
    t.height = height;
    t.internalFormat = internalFormat;
    t.texture = gpu::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(t.texture.get(), 1, internalFormat, width, height);
    const GLint filter = linearFilter ? GL_LINEAR : GL_NEAREST;
    glTextureParameteri(t.texture.get(), GL_TEXTURE_MIN_FILTER, filter);
    glTextureParameteri(t.texture.get(), GL_TEXTURE_MAG_FILTER, filter);
    glTextureParameteri(t.texture.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t.texture.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    t.fbo = gpu::createFramebuffer();
    glNamedFramebufferTexture(t.fbo.get(), GL_COLOR_ATTACHMENT0, t.texture.get(), 0);
    if (depthStencil != 0) {
        glNamedFramebufferTexture(t.fbo.get(), GL_DEPTH_STENCIL_ATTACHMENT, depthStencil, 0);
    }
    return t;
}

void RenderTarget::bindForDrawing() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    glViewport(0, 0, width, height);
}

std::size_t bytesPerTexel(GLenum f) {
    switch (f) {
    case GL_RGBA32F:
        return 16;
    case GL_RGBA16F:
        return 8;
    case GL_RG32F:
        return 8;
    case GL_R32F:
    case GL_DEPTH24_STENCIL8:
    case GL_RGBA8:
        return 4;
    case GL_R16F:
        return 2;
    case GL_R8:
        return 1;
    default:
        return 4;
    }
}

const char* formatName(GLenum f) {
    switch (f) {
    case GL_RGBA32F:
        return "RGBA32F";
    case GL_RGBA16F:
        return "RGBA16F";
    case GL_RG32F:
        return "RG32F";
    case GL_R32F:
        return "R32F";
    case GL_R16F:
        return "R16F";
    case GL_R8:
        return "R8";
    case GL_RGBA8:
        return "RGBA8";
    case GL_DEPTH24_STENCIL8:
        return "D24S8";
    default:
        return "?";
    }
}

} // namespace ppfx::deferred
