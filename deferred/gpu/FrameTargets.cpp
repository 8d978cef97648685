#include "gpu/FrameTargets.h"

namespace ppfx::deferred {

GLenum gbufferFormat(GBufferPrecision p) {
    return p == GBufferPrecision::Half ? GL_RGBA16F : GL_RGBA32F;
}

FrameTargets::FrameTargets(int width, int height, GBufferPrecision precision, unsigned gbufferTargets)
    : width_(width), height_(height), colourFormat_(gbufferFormat(precision)) {
    depthStencil_ = gpu::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(depthStencil_.get(), 1, GL_DEPTH24_STENCIL8, width, height);
    gbufferFbo_ = gpu::createFramebuffer();
    std::array<GLenum, 4> draw{GL_NONE, GL_NONE, GL_NONE, GL_NONE};
    for (int i = 0; i < 4; ++i) {
        if ((gbufferTargets & (1u << i)) == 0) {
            continue;
        }
        gpu::TextureHandle& t = rt_[static_cast<std::size_t>(i)];
        t = gpu::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(t.get(), 1, colourFormat_, width, height);
        glTextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(t.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glNamedFramebufferTexture(gbufferFbo_.get(), GL_COLOR_ATTACHMENT0 + i, t.get(), 0);
        draw[static_cast<std::size_t>(i)] = GL_COLOR_ATTACHMENT0 + i;
    }
    glNamedFramebufferDrawBuffers(gbufferFbo_.get(), 4, draw.data());
    glNamedFramebufferTexture(gbufferFbo_.get(), GL_DEPTH_STENCIL_ATTACHMENT, depthStencil_.get(), 0);
    // The image is FP16 like the original's targets unless the GBuffer is FP32: then the lighting sums keep
    // the same precision as their inputs.
    for (RenderTarget& t : hdr_) {
        t = RenderTarget::create(width, height, colourFormat_, depthStencil_.get(), true);
    }
}

} // namespace ppfx::deferred
