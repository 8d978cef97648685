#include "gpu/DownscaleBlur.h"

#include "gpu/Uniforms.h"

#include <algorithm>
#include <cmath>

namespace ppfx::deferred {

std::pair<int, int> DownscaleBlur::size(int width, int height, double downscale) {
    const double d = downscale >= 1.0 ? downscale : 1.0;
    const int w = std::max(1, static_cast<int>(std::min(static_cast<double>(width), std::floor(width / d))));
    const int h =
        std::max(1, static_cast<int>(std::min(static_cast<double>(height), std::floor(height / d))));
    return {w, h};
}

const std::vector<float>& DownscaleBlur::weights() {
    static const std::vector<float> w = [] {
        std::vector<double> g(13);
        double sum = 0.0;
        for (int i = 0; i < 13; ++i) {
            const double x = i - 6;
            g[static_cast<std::size_t>(i)] = std::exp(-x * x / 8.0); // sigma = 2
            sum += g[static_cast<std::size_t>(i)];
        }
        std::vector<float> out;
        for (double v : g) {
            out.push_back(static_cast<float>(v / sum));
        }
        return out;
    }();
    return w;
}

bool DownscaleBlur::create(int width, int height, double downscale, int blurPasses, GLenum format,
                           const Defines& downDefines, ShaderCache& shaders, Diagnostics& diags) {
    down_ = shaders.get("deferred/screen.vert", "deferred/BoxDown.frag", downDefines, diags);
    blur_ = shaders.get("deferred/screen.vert", "deferred/Blur13.frag", {}, diags);
    if (down_ == nullptr || blur_ == nullptr) {
        down_ = nullptr;
        return false;
    }
    passes_ = std::max(0, blurPasses);
    const auto [w, h] = size(width, height, downscale);
    for (RenderTarget& t : targets_) {
        t = RenderTarget::create(w, h, format, 0, true);
    }
    glProgramUniform1fv(blur_->get(), uniformLocation(*blur_, "uWeights[0]"), 13, weights().data());
    return true;
}

GLuint DownscaleBlur::run(GLuint source, GLuint emptyVao) const {
    glDisable(GL_BLEND);
    glBindVertexArray(emptyVao);
    glUseProgram(down_->get());
    // Programs are shared through the ShaderCache, so per-use uniforms are set on every run.
    setUniform(*down_, "uOutputSize", glm::vec2(targets_[0].width, targets_[0].height));
    bindTexture(*down_, "uSource", 0, source);
    targets_[0].bindForDrawing();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glUseProgram(blur_->get());
    const GLint dir = uniformLocation(*blur_, "uDirection");
    for (int i = 0; i < passes_; ++i) {
        // Horizontal on even passes, vertical on odd ones, as the original.
        glProgramUniform2i(blur_->get(), dir, i % 2 == 0 ? 1 : 0, i % 2 == 0 ? 0 : 1);
        bindTexture(*blur_, "uSource", 0, targets_[static_cast<std::size_t>(i % 2)].texture.get());
        targets_[static_cast<std::size_t>((i + 1) % 2)].bindForDrawing();
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    return targets_[static_cast<std::size_t>(passes_ % 2)].texture.get();
}

std::size_t DownscaleBlur::bytes() const {
    std::size_t n = 0;
    for (const RenderTarget& t : targets_) {
        n += static_cast<std::size_t>(t.width) * t.height * bytesPerTexel(t.internalFormat);
    }
    return n;
}

} // namespace ppfx::deferred
