// One colour texture with its framebuffer: the unit every deferred pass renders into. Immutable storage,
// one level, clamp-to-edge; filtering is chosen by the sampler state of the pass that reads it.
#pragma once

#include "gpu/Gl.h"
#include "gpu/GlObject.h"

#include <cstddef>
#include <string>

namespace ppfx::deferred {

struct RenderTarget {
    gpu::TextureHandle texture;
    gpu::FramebufferHandle fbo;
    int width = 0;
    int height = 0;
    GLenum internalFormat = 0;

    // depthStencil (0 = none) is attached as well, for passes that test the GBuffer's stencil.
    static RenderTarget create(int width, int height, GLenum internalFormat, GLuint depthStencil = 0,
                               bool linearFilter = true);
    void bindForDrawing() const; // framebuffer and viewport
    [[nodiscard]] bool valid() const { return static_cast<bool>(texture); }
};

// Bytes per texel of the formats the renderer allocates (for the memory report).
std::size_t bytesPerTexel(GLenum internalFormat);
const char* formatName(GLenum internalFormat);

} // namespace ppfx::deferred
