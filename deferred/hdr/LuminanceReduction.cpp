#include "hdr/LuminanceReduction.h"

#include "gpu/Uniforms.h"

#include <cmath>
#include <limits>

namespace ppfx::deferred {

std::vector<std::pair<int, int>> LuminanceReduction::levelSizes(int width, int height) {
    std::vector<std::pair<int, int>> sizes;
    int w = width;
    int h = height;
    do {
        w = (w + 1) / 2; // an axis at 1 stays 1
        h = (h + 1) / 2;
        sizes.emplace_back(w, h);
    } while (w > 1 || h > 1);
    return sizes;
}

bool LuminanceReduction::create(int width, int height, bool backgroundMask, ShaderCache& shaders,
                                Diagnostics& diags) {
    width_ = width;
    height_ = height;
    const Defines d = backgroundMask ? Defines{{"BACKGROUND_MASK", "1"}} : Defines{};
    log_ = shaders.get("deferred/screen.vert", "deferred/LuminanceLog.frag", d, diags);
    reduce_ = shaders.get("deferred/screen.vert", "deferred/LuminanceReduce.frag", {}, diags);
    if (log_ == nullptr || reduce_ == nullptr) {
        return false;
    }
    levels_.clear();
    for (const auto& [w, h] : levelSizes(width, height)) {
        levels_.push_back(RenderTarget::create(w, h, GL_RGBA32F, 0, false));
    }
    return true;
}

std::size_t LuminanceReduction::bytes() const {
    std::size_t n = 0;
    for (const RenderTarget& t : levels_) {
        n += static_cast<std::size_t>(t.width) * t.height * 16;
    }
    return n;
}

LogAverageLuminance LuminanceReduction::measure(GLuint image, const glm::vec3& weights, GLuint emptyVao,
                                                GLuint mask, std::uint64_t* background) const {
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glBindVertexArray(emptyVao);
    glUseProgram(log_->get());
    setUniform(*log_, "uLuminanceWeights", weights);
    setUniform(*log_, "uFloatMax", std::numeric_limits<float>::max());
    bindTexture(*log_, "uImage", 0, image);
    if (mask != 0) {
        bindTexture(*log_, "uMask", 1, mask);
    }
    levels_.front().bindForDrawing();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glUseProgram(reduce_->get());
    for (std::size_t i = 1; i < levels_.size(); ++i) {
        bindTexture(*reduce_, "uLevel", 0, levels_[i - 1].texture.get());
        levels_[i].bindForDrawing();
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    float texel[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glGetTextureImage(levels_.back().texture.get(), 0, GL_RGBA, GL_FLOAT, sizeof(texel), texel);
    LogAverageLuminance r;
    const std::uint64_t total = static_cast<std::uint64_t>(width_) * static_cast<std::uint64_t>(height_);
    r.counted = static_cast<std::uint64_t>(texel[1]);
    r.excludedNonFinite = static_cast<std::uint64_t>(texel[2]);
    const auto empty = static_cast<std::uint64_t>(texel[3]);
    if (background != nullptr) {
        *background = empty;
    }
    r.excludedNegative = total - std::min(total, r.counted + r.excludedNonFinite + empty);
    if (r.counted > 0) {
        r.logMean = texel[0];
        r.average = static_cast<double>(std::exp(texel[0]));
    }
    return r;
}

} // namespace ppfx::deferred
