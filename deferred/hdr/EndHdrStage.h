// EndHDR on the GPU (reference §4.16): the log-average luminance by reduction, Pattanaik light adaptation
// over frames, the HDR bloom and Reinhard tone mapping with gamma, from an HDR texture into an LDR target.
// One object per image size; it keeps the adapted luminance between frames. Used by the deferred renderer's
// EndHDR pass; its settings come from the pass's parameters and flags.
#pragma once

#include "gpu/DownscaleBlur.h"
#include "gpu/RenderTarget.h"
#include "gpu/ShaderCache.h"
#include "hdr/LuminanceReduction.h"
#include "renderer/RendererFile.h"

#include <optional>
#include <vector>

namespace ppfx::deferred {

struct EndHdrSettings {
    glm::vec3 luminanceWeights{0.2125f, 0.7154f, 0.0721f};
    double key = 0.72;
    double whiteLevel = 100.0;
    double averageLuminance = 0.02; // used when automatic is false
    double tau = 0.5;               // adaptation rate, 1/s
    double bloomThreshold = 0.5;
    double bloomFactor = 1.0;
    int bloomBlurPasses = 4;
    double bloomDownscale = 8.0;
    double gamma = 2.2;
    bool toneMapping = true;
    bool automaticAverage = true;
    bool lightAdaptation = true;
    bool bloom = true;
    bool gammaCorrection = true;
    bool originalColourScaling = false;
    // Leave pixels without a surface out of the average (the renderer without an environment: empty space
    // is not dark light). measure() then needs the GBuffer's RT1.
    bool maskBackground = false;
    // The bloom's targets: half floats as the original; float where the image is float (a half-float bloom
    // adds its rounding, ~1e-5 here, to every pixel).
    unsigned bloomFormat = 0x881A; // GL_RGBA16F

    static EndHdrSettings fromPass(const RendererPassDef& def);
};

// What one frame measured, for reports and tests.
struct EndHdrFrame {
    LogAverageLuminance measured; // this frame's image (empty counts when not automatic)
    std::uint64_t background = 0; // pixels left out as empty background
    double adapted = 0.0;         // the luminance the tone map used
};

class EndHdrStage {
public:
    bool create(int width, int height, const EndHdrSettings& settings, ShaderCache& shaders,
                Diagnostics& diags);
    // Reads `image` (width x height), writes the LDR result into `output`'s framebuffer. dt in seconds since
    // the previous frame; the first frame adapts to its own luminance.
    // mask: the GBuffer's RT1 when settings.maskBackground.
    EndHdrFrame render(GLuint image, const RenderTarget& output, double dt, GLuint emptyVao, GLuint mask = 0);
    // The pieces of render(), for the library's EndHDR effect, whose material shader does the final step:
    // the luminance measurement with the adaptation step, and the bloom texture (0 when the bloom is off).
    EndHdrFrame measure(GLuint image, double dt, GLuint emptyVao, GLuint mask = 0);
    GLuint bloom(GLuint image, double average, GLuint emptyVao);
    void resetAdaptation() { adapted_.reset(); }

    [[nodiscard]] std::size_t bytes() const;
    [[nodiscard]] const EndHdrSettings& settings() const { return settings_; }

    // What the plan reports: variants by name.
    static Defines finalDefines(const EndHdrSettings& s);
    static bool bloomRuns(const EndHdrSettings& s) { return s.bloom && s.bloomFactor != 0.0; }

private:
    int width_ = 0;
    int height_ = 0;
    EndHdrSettings settings_;
    LuminanceReduction reduction_;
    const gpu::Program* final_ = nullptr;
    DownscaleBlur bloom_;
    std::optional<double> adapted_;
};

} // namespace ppfx::deferred
