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
    if (settings.automaticAverage &&
        !reduction_.create(width, height, settings.maskBackground, shaders, diags)) {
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
        if (!bloom_.create(width, height, settings.bloomDownscale, settings.bloomBlurPasses,
                           settings.bloomFormat, d, shaders, diags)) {
            return false;
        }
    }
    return true;
}

std::size_t EndHdrStage::bytes() const {
    return reduction_.bytes() + (bloom_.valid() ? bloom_.bytes() : 0);
}

namespace {

void setToneMapUniforms(const gpu::Program& p, const EndHdrSettings& s, double average) {
    setUniform(p, "LuminanceConvert", s.luminanceWeights);
    setUniform(p, "Key", static_cast<float>(s.key));
    setUniform(p, "WhiteLevel", static_cast<float>(s.whiteLevel));
    setUniform(p, "AverageLuminance", static_cast<float>(average));
}

} // namespace

EndHdrFrame EndHdrStage::measure(GLuint image, double dt, GLuint emptyVao, GLuint mask) {
    EndHdrFrame frame;
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    double average = settings_.averageLuminance;
    if (settings_.automaticAverage) {
        frame.measured =
            reduction_.measure(image, settings_.luminanceWeights, emptyVao, mask, &frame.background);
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
    return frame;
}

GLuint EndHdrStage::bloom(GLuint image, double average, GLuint emptyVao) {
    if (!bloomRuns(settings_)) {
        return 0;
    }
    const gpu::Program& down = *bloom_.downProgram();
    setToneMapUniforms(down, settings_, average);
    setUniform(down, "BloomBrightThreshold", static_cast<float>(settings_.bloomThreshold));
    return bloom_.run(image, emptyVao);
}

EndHdrFrame EndHdrStage::render(GLuint image, const RenderTarget& output, double dt, GLuint emptyVao,
                                GLuint mask) {
    const EndHdrFrame frame = measure(image, dt, emptyVao, mask);
    const double average = frame.adapted;
    const GLuint bloom = this->bloom(image, average, emptyVao);
    glUseProgram(final_->get());
    setToneMapUniforms(*final_, settings_, average);
    setUniform(*final_, "BloomFactor", static_cast<float>(settings_.bloomFactor));
    setUniform(*final_, "Gamma", static_cast<float>(settings_.gamma));
    bindTexture(*final_, "SourceColor", 0, image);
    if (bloom != 0) {
        bindTexture(*final_, "Bloom", 1, bloom);
    }
    output.bindForDrawing();
    glBindVertexArray(emptyVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    return frame;
}

} // namespace ppfx::deferred
