#include "hdr/EndHdrStage.h"

#include "gpu/Uniforms.h"
#include "math/Adaptation.h"
#include "renderer/RenderPlan.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfx::deferred {

EndHdrSettings EndHdrSettings::fromPass(const RendererPassDef& def) {
    EndHdrSettings s;
    s.luminanceWeights = {passValue(def, "LuminanceConvert", 0), passValue(def, "LuminanceConvert", 1),
                          passValue(def, "LuminanceConvert", 2)};
    s.key = passValue(def, "Key");
    s.whiteLevel = passValue(def, "WhiteLevel");
    s.averageLuminance = passValue(def, "AverageLuminance");
    s.tau = passValue(def, "Tau");
    s.bloomThreshold = passValue(def, "BloomBrightThreshold");
    s.bloomFactor = passValue(def, "BloomFactor");
    s.bloomBlurPasses = std::max(0, static_cast<int>(passValue(def, "BloomBlurPasses")));
    s.bloomDownscale = passValue(def, "BloomDownscale");
    s.gamma = passValue(def, "Gamma");
    s.toneMapping = !def.hasFlag("NoToneMapping");
    s.automaticAverage = !def.hasFlag("NoAutomaticAverageLuminance");
    s.lightAdaptation = !def.hasFlag("NoLightAdaptation");
    s.bloom = !def.hasFlag("NoBloom");
    s.gammaCorrection = !def.hasFlag("NoGammaCorrection");
    const auto scaling = def.choices.find("ColourScaling");
    s.originalColourScaling = scaling != def.choices.end() && scaling->second == "Original";
    return s;
}

std::pair<int, int> EndHdrStage::bloomSize(int width, int height, double downscale) {
    // NaN or below 1 acts as 1 (the original's minimum); a huge factor gives 1x1.
    const double d = downscale >= 1.0 ? downscale : 1.0;
    const int w = std::max(1, static_cast<int>(std::min(static_cast<double>(width), std::floor(width / d))));
    const int h =
        std::max(1, static_cast<int>(std::min(static_cast<double>(height), std::floor(height / d))));
    return {w, h};
}

std::vector<float> EndHdrStage::blurWeights() {
    std::vector<double> w(13);
    double sum = 0.0;
    for (int i = 0; i < 13; ++i) {
        const double x = i - 6;
        w[static_cast<std::size_t>(i)] = std::exp(-x * x / 8.0); // sigma = 2
        sum += w[static_cast<std::size_t>(i)];
    }
    std::vector<float> out;
    for (double v : w) {
        out.push_back(static_cast<float>(v / sum));
    }
    return out;
}

Defines EndHdrStage::finalDefines(const EndHdrSettings& s) {
    Defines d;
    if (s.toneMapping) {
        d.emplace_back("TONE_MAPPING", "1");
    }
    if (bloomRuns(s)) {
        d.emplace_back("BLOOM", "1");
    }
    if (s.gammaCorrection && s.gamma > 0.0) {
        d.emplace_back("GAMMA_CORRECTION", "1");
    }
    if (s.originalColourScaling) {
        d.emplace_back("ORIGINAL_COLOUR_SCALING", "1");
    }
    return d;
}

bool EndHdrStage::create(int width, int height, const EndHdrSettings& settings, ShaderCache& shaders,
                         Diagnostics& diags) {
    width_ = width;
    height_ = height;
    settings_ = settings;
    if (settings.automaticAverage && !reduction_.create(width, height, shaders, diags)) {
        return false;
    }
    final_ = shaders.get("deferred/screen.vert", "deferred/EndHDR.frag", finalDefines(settings), diags);
    if (final_ == nullptr) {
        return false;
    }
    if (bloomRuns(settings)) {
        Defines d{{"BLOOM", "1"}};
        if (settings.toneMapping) {
            d.emplace_back("TONE_MAPPING", "1");
        }
        if (settings.originalColourScaling) {
            d.emplace_back("ORIGINAL_COLOUR_SCALING", "1");
        }
        bloomDown_ = shaders.get("deferred/screen.vert", "deferred/BoxDown.frag", d, diags);
        blur_ = shaders.get("deferred/screen.vert", "deferred/Blur13.frag", {}, diags);
        if (bloomDown_ == nullptr || blur_ == nullptr) {
            return false;
        }
        const auto [bw, bh] = bloomSize(width, height, settings.bloomDownscale);
        for (RenderTarget& t : bloom_) {
            t = RenderTarget::create(bw, bh, GL_RGBA16F, 0, true);
        }
    }
    return true;
}

std::size_t EndHdrStage::bytes() const {
    std::size_t n = reduction_.bytes();
    for (const RenderTarget& t : bloom_) {
        if (t.valid()) {
            n += static_cast<std::size_t>(t.width) * t.height * 8;
        }
    }
    return n;
}

namespace {

void setToneMapUniforms(const gpu::Program& p, const EndHdrSettings& s, double average) {
    setUniform(p, "uLuminanceWeights", s.luminanceWeights);
    setUniform(p, "uKey", static_cast<float>(s.key));
    setUniform(p, "uWhiteLevel", static_cast<float>(s.whiteLevel));
    setUniform(p, "uAverageLuminance", static_cast<float>(average));
    setUniform(p, "uFloatMax", std::numeric_limits<float>::max());
}

} // namespace

EndHdrFrame EndHdrStage::render(GLuint image, const RenderTarget& output, double dt, GLuint emptyVao) {
    EndHdrFrame frame;
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    double average = settings_.averageLuminance;
    if (settings_.automaticAverage) {
        frame.measured = reduction_.measure(image, settings_.luminanceWeights, emptyVao);
        const double current = frame.measured.average;
        // Adaptation runs on the CPU in double (deferred/math/Adaptation.h, the reference itself): the 1x1
        // readback happens anyway, and the state is one number.
        if (!settings_.lightAdaptation || !adapted_) {
            adapted_ = current;
        } else {
            adapted_ = adaptLuminance(*adapted_, current, dt, settings_.tau);
        }
        average = *adapted_;
    }
    frame.adapted = average;
    glBindVertexArray(emptyVao);
    if (bloomRuns(settings_)) {
        glUseProgram(bloomDown_->get());
        setToneMapUniforms(*bloomDown_, settings_, average);
        setUniform(*bloomDown_, "uBrightThreshold", static_cast<float>(settings_.bloomThreshold));
        setUniform(*bloomDown_, "uOutputSize", glm::vec2(bloom_[0].width, bloom_[0].height));
        bindTexture(*bloomDown_, "uSource", 0, image);
        bloom_[0].bindForDrawing();
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glUseProgram(blur_->get());
        const std::vector<float> w = blurWeights();
        glProgramUniform1fv(blur_->get(), uniformLocation(*blur_, "uWeights[0]"), 13, w.data());
        for (int i = 0; i < settings_.bloomBlurPasses; ++i) {
            const int dir = i % 2;
            glProgramUniform2i(blur_->get(), uniformLocation(*blur_, "uDirection"), dir == 0 ? 1 : 0,
                               dir == 0 ? 0 : 1);
            bindTexture(*blur_, "uSource", 0, bloom_[i % 2].texture.get());
            bloom_[(i + 1) % 2].bindForDrawing();
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
    }
    glUseProgram(final_->get());
    setToneMapUniforms(*final_, settings_, average);
    setUniform(*final_, "uBloomFactor", static_cast<float>(settings_.bloomFactor));
    setUniform(*final_, "uInverseGamma",
               static_cast<float>(settings_.gamma > 0.0 ? 1.0 / settings_.gamma : 1.0));
    bindTexture(*final_, "uImage", 0, image);
    if (bloomRuns(settings_)) {
        bindTexture(*final_, "uBloom", 1, bloom_[settings_.bloomBlurPasses % 2].texture.get());
    }
    output.bindForDrawing();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    return frame;
}

} // namespace ppfx::deferred
