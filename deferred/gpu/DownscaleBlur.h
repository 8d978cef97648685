// Downscale by an exact box filter, then separable 13-tap Gaussians ping-ponging between two small targets:
// the blur of Glow, DOF and the HDR bloom (reference §4.8, §4.14, §4.16 C). The downscale shader takes extra
// defines (the bloom's tone map and bright pass), whose uniforms the caller sets through downProgram().
#pragma once

#include "gpu/RenderTarget.h"
#include "gpu/ShaderCache.h"

#include <array>
#include <utility>
#include <vector>

namespace ppfx::deferred {

class DownscaleBlur {
public:
    bool create(int width, int height, double downscale, int blurPasses, GLenum format,
                const Defines& downDefines, ShaderCache& shaders, Diagnostics& diags);
    // Returns the texture holding the result.
    GLuint run(GLuint source, GLuint emptyVao) const;
    [[nodiscard]] const gpu::Program* downProgram() const { return down_; }
    [[nodiscard]] std::size_t bytes() const;
    [[nodiscard]] bool valid() const { return down_ != nullptr; }

    // floor(size / downscale), at least 1x1; a factor below 1 or NaN counts as 1.
    static std::pair<int, int> size(int width, int height, double downscale);
    // The 13 weights of a sigma-2 Gaussian, normalised to sum 1 (the original's summed to 0.998975).
    static const std::vector<float>& weights();

private:
    const gpu::Program* down_ = nullptr;
    const gpu::Program* blur_ = nullptr;
    int passes_ = 0;
    std::array<RenderTarget, 2> targets_;
};

} // namespace ppfx::deferred
