// PostProcessEndHDR: the class of the library's EndHDR effect (effects/EndHDR.pp). Its GPU hook runs the
// renderer's EndHDR stage on the pass's input: the log-average luminance by reduction, the adaptation step
// across frames, the bloom; the pass's material (ColorEndHDR.mat, shader deferred/EndHDR.frag) then tone maps
// with the measured AverageLuminance and adds the bloom. Display encoding is left to the chain's egress.
#include "effects/DeferredClasses.h"
#include "gpu/GlObject.h"
#include "hdr/EndHdrStage.h"

#include <memory>

namespace ppfx::deferred {

namespace {

EndHdrSettings settingsFrom(const runtime::ParameterBlock& p) {
    EndHdrSettings s;
    if (const runtime::ParamValue* w = p.find("LuminanceConvert"); w != nullptr && w->values.size() == 3) {
        s.luminanceWeights = {w->values[0], w->values[1], w->values[2]};
    }
    s.key = p.scalar("Key", s.key);
    s.whiteLevel = p.scalar("WhiteLevel", s.whiteLevel);
    s.averageLuminance = p.scalar("AverageLuminance", s.averageLuminance);
    s.automaticAverage = p.scalar("AutomaticAverageLuminance", 1.0) != 0.0;
    s.lightAdaptation = p.scalar("LightAdaptation", 1.0) != 0.0;
    s.tau = p.scalar("Tau", s.tau);
    s.bloomThreshold = p.scalar("BloomBrightThreshold", s.bloomThreshold);
    s.bloomFactor = p.scalar("BloomFactor", s.bloomFactor);
    s.bloomBlurPasses = static_cast<int>(p.scalar("BloomBlurPasses", s.bloomBlurPasses));
    s.bloomDownscale = p.scalar("BloomDownscale", s.bloomDownscale);
    s.gammaCorrection = false;  // the chain's egress encodes for the output file
    s.bloomFormat = GL_RGBA32F; // the bloom is small; float keeps float chains at float precision
    return s;
}

class EndHdrHook final : public runtime::PassGpuHook {
public:
    bool prepare(int width, int height, const runtime::ParameterBlock& params,
                 const format::SearchPaths& paths, Diagnostics& diags) override {
        shaders_ = std::make_unique<ShaderCache>(paths);
        stage_ = EndHdrStage();
        if (!stage_.create(width, height, settingsFrom(params), *shaders_, diags)) {
            return false;
        }
        vao_ = gpu::createVertexArray();
        // The shader always adds a bloom; without one it samples black.
        black_ = gpu::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(black_.get(), 1, GL_RGBA16F, 1, 1);
        const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        glClearTexImage(black_.get(), 0, GL_RGBA, GL_FLOAT, zero);
        return true;
    }

    void beforeDraw(unsigned source, const runtime::FrameTime& time, runtime::ParameterBlock& params,
                    std::vector<std::pair<std::string, unsigned>>& textures) override {
        for (GLuint unit = 0; unit < 2; ++unit) {
            glBindSampler(unit, 0); // the stage's fetches use the textures' own state
        }
        const EndHdrFrame frame = stage_.measure(source, time.dt, vao_.get());
        params.setFloats("AverageLuminance", {frame.adapted});
        const GLuint bloom = stage_.bloom(source, frame.adapted, vao_.get());
        textures.emplace_back("Bloom", bloom != 0 ? bloom : black_.get());
    }

    [[nodiscard]] std::vector<std::string> providedTextures() const override { return {"Bloom"}; }
    // settingsFrom's reads that no uniform of EndHDR.frag has.
    [[nodiscard]] std::vector<std::string> readParameters() const override {
        return {"AutomaticAverageLuminance", "LightAdaptation", "Tau",        "BloomBrightThreshold",
                "BloomBlurPasses",           "BloomDownscale",  "WhiteLevel", "Key",
                "LuminanceConvert",          "AverageLuminance"};
    }

private:
    std::unique_ptr<ShaderCache> shaders_;
    EndHdrStage stage_;
    gpu::VertexArrayHandle vao_;
    gpu::TextureHandle black_;
};

} // namespace

void registerDeferredClasses(runtime::Registries& registries) {
    runtime::PassClassInfo info;
    info.name = "PostProcessEndHDR";
    info.description =
        "EndHDR of the deferred renderer on any image: log-average luminance by GPU reduction, "
        "light adaptation over frames, HDR bloom; the material tone maps (Reinhard)";
    info.gpu = [] { return std::make_unique<EndHdrHook>(); };
    registries.classes.add(std::move(info));
}

} // namespace ppfx::deferred
