// The targets every deferred frame shares: the GBuffer (four colour targets, only those a running pass reads
// are allocated) with its depth/stencil, and the two HDR images the passes ping-pong between (the original's
// SRPBegin A/B). The depth/stencil texture is attached to both HDR framebuffers too, so Ambient can test the
// GBuffer's stencil while writing the image.
#pragma once

#include "gpu/RenderTarget.h"
#include "renderer/GBufferLayout.h"

#include <array>

namespace ppfx::deferred {

class FrameTargets {
public:
    // gbufferTargets: GBufferRead bits of the colour targets to allocate.
    FrameTargets(int width, int height, GBufferPrecision precision, unsigned gbufferTargets);

    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    [[nodiscard]] GLenum colourFormat() const { return colourFormat_; }

    // GBuffer: texture of RT i (0 when not allocated), its framebuffer with all allocated targets.
    [[nodiscard]] GLuint rt(int i) const { return rt_[static_cast<std::size_t>(i)].get(); }
    [[nodiscard]] GLuint gbufferFbo() const { return gbufferFbo_.get(); }
    [[nodiscard]] GLuint depthStencil() const { return depthStencil_.get(); }

    // The HDR image: the current one (written by additive passes, read by the next), the other one (written
    // by passes that read the current image), swap() makes the other current.
    [[nodiscard]] const RenderTarget& current() const { return hdr_[current_]; }
    [[nodiscard]] const RenderTarget& other() const { return hdr_[1 - current_]; }
    void swap() { current_ = 1 - current_; }
    void resetSwap() { current_ = 0; }

private:
    int width_;
    int height_;
    GLenum colourFormat_;
    std::array<gpu::TextureHandle, 4> rt_;
    gpu::TextureHandle depthStencil_;
    gpu::FramebufferHandle gbufferFbo_;
    std::array<RenderTarget, 2> hdr_;
    int current_ = 0;
};

GLenum gbufferFormat(GBufferPrecision p);

} // namespace ppfx::deferred
