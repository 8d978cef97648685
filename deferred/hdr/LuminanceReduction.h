// The log-average luminance of an image on the GPU (scheme and float simulation: deferred/math/Luminance.h):
// one log pass into a ceil-halved RGBA32F level, then count-weighted 2x2 reductions down to 1x1, read back
// as 16 bytes. Exact for every size (odd, 1x1, 1x4097): no pixel is dropped or counted twice.
#pragma once

#include "gpu/RenderTarget.h"
#include "gpu/ShaderCache.h"
#include "math/Luminance.h"

#include <glm/glm.hpp>
#include <vector>

namespace ppfx::deferred {

class LuminanceReduction {
public:
    // Needs a current context; returns false after reporting shader errors. backgroundMask: measure() takes
    // a GBuffer RT1 whose depth 0 marks pixels to leave out.
    bool create(int width, int height, bool backgroundMask, ShaderCache& shaders, Diagnostics& diags);
    // image: a texture of the created size (RGB used). weights: the luminance weights. mask: RT1 when
    // created with a background mask.
    LogAverageLuminance measure(GLuint image, const glm::vec3& weights, GLuint emptyVao, GLuint mask = 0,
                                std::uint64_t* background = nullptr) const;
    // The levels' sizes, first (log pass) to last (1x1), and their memory.
    [[nodiscard]] const std::vector<RenderTarget>& levels() const { return levels_; }
    [[nodiscard]] std::size_t bytes() const;

    // The level sizes for an image of this size, without GL (for the plan).
    static std::vector<std::pair<int, int>> levelSizes(int width, int height);

private:
    int width_ = 0;
    int height_ = 0;
    const gpu::Program* log_ = nullptr;
    const gpu::Program* reduce_ = nullptr;
    std::vector<RenderTarget> levels_;
};

} // namespace ppfx::deferred
