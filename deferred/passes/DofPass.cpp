// DOF: depth of field from the GBuffer's linear depth (reference §4.14). The original took its depths from a
// camera modifier; here they are the pass's parameters in the scene-renderer file (view depth units). Left
// out when EffectWeight is 0.
#include "gpu/DownscaleBlur.h"
#include "gpu/Uniforms.h"
#include "passes/PassRegistry.h"

#include <algorithm>

namespace ppfx::deferred {

namespace {

Defines finalDefines(const RendererPassDef& def) {
    Defines d;
    if (def.hasFlag("DebugDepthBlur")) {
        d.emplace_back("DEBUG_DEPTH_BLUR", "1");
    } else if (def.hasFlag("DebugBlur")) {
        d.emplace_back("DEBUG_BLUR", "1");
    }
    return d;
}

GLenum imageFormat(GBufferPrecision p) {
    return p == GBufferPrecision::Half ? GL_RGBA16F : GL_RGBA32F;
}

void plan(const PlanContext& ctx, PassPlan& p) {
    if (passValue(ctx.def, "EffectWeight") == 0.0 && finalDefines(ctx.def).empty()) {
        p.runs = false;
        p.reason = "EffectWeight is 0";
        return;
    }
    const GLenum f = imageFormat(ctx.renderer.precision);
    p.targets.push_back(targetSpec("DOF.factorImage", ctx.width, ctx.height, f));
    const auto [w, h] = DownscaleBlur::size(ctx.width, ctx.height, passValue(ctx.def, "BlurDownscale"));
    p.targets.push_back(targetSpec("DOF.blurA", w, h, f));
    p.targets.push_back(targetSpec("DOF.blurB", w, h, f));
    p.variants.push_back("DofFinal.frag: " + definesText(finalDefines(ctx.def)));
    p.gbufferReads = kReadRT1;
}

class DofPass final : public DeferredPass {
public:
    DofPass(const gpu::Program& factor, const gpu::Program& final, DownscaleBlur blur,
            RenderTarget factorImage, const RendererPassDef& def)
        : factor_(factor), final_(final), blur_(std::move(blur)), factorImage_(std::move(factorImage)) {
        weight_ = static_cast<float>(passValue(def, "EffectWeight"));
        focal_ = static_cast<float>(passValue(def, "FocalPlaneDepth"));
        // The original's guards: the near plane not behind the focal plane, the far plane not in front.
        near_ = std::min(static_cast<float>(passValue(def, "NearPlaneDepth")), focal_);
        far_ = std::max(static_cast<float>(passValue(def, "FarPlaneDepth")), focal_);
        cutoff_ = std::clamp(static_cast<float>(passValue(def, "BlurrinessCutoff")), 0.0f, 1.0f);
    }

    void render(FrameState& f) override {
        glDisable(GL_BLEND);
        factorImage_.bindForDrawing();
        glUseProgram(factor_.get());
        bindTexture(factor_, "uImage", 0, f.targets.current().texture.get());
        bindTexture(factor_, "uRT1", 1, f.targets.rt(1));
        setUniform(factor_, "uNear", near_);
        setUniform(factor_, "uFocal", focal_);
        setUniform(factor_, "uFar", far_);
        setUniform(factor_, "uCutoff", cutoff_);
        drawFullscreen(f);
        const GLuint blurred = blur_.run(factorImage_.texture.get(), f.emptyVao);
        f.targets.other().bindForDrawing();
        glUseProgram(final_.get());
        bindTexture(final_, "uFactorImage", 0, factorImage_.texture.get());
        bindTexture(final_, "uBlur", 1, blurred);
        bindTexture(final_, "uImage", 2, f.targets.current().texture.get());
        setUniform(final_, "uEffectWeight", weight_);
        drawFullscreen(f);
        f.targets.swap();
    }

private:
    const gpu::Program& factor_;
    const gpu::Program& final_;
    DownscaleBlur blur_;
    RenderTarget factorImage_;
    float weight_ = 1.0f;
    float near_ = 0.5f;
    float focal_ = 5.0f;
    float far_ = 10.0f;
    float cutoff_ = 0.8f;
};

std::unique_ptr<DeferredPass> create(PassSetup& s) {
    const GLenum format = imageFormat(s.plan.precision);
    const gpu::Program* factor =
        s.shaders.get("deferred/screen.vert", "deferred/DofFactor.frag", {}, s.diags);
    const gpu::Program* final =
        s.shaders.get("deferred/screen.vert", "deferred/DofFinal.frag", finalDefines(s.def), s.diags);
    DownscaleBlur blur;
    const bool blurOk =
        blur.create(s.plan.width, s.plan.height, passValue(s.def, "BlurDownscale"),
                    static_cast<int>(passValue(s.def, "BlurPasses")), format, {}, s.shaders, s.diags);
    if (factor == nullptr || final == nullptr || !blurOk) {
        return nullptr;
    }
    return std::make_unique<DofPass>(*factor, *final, std::move(blur),
                                     RenderTarget::create(s.plan.width, s.plan.height, format, 0, true),
                                     s.def);
}

} // namespace

void registerDofPass(PassRegistry& r) {
    r.add({"DOF", plan, create});
}

} // namespace ppfx::deferred
