// Glow: the self-illumination of materials with a glow factor, downscaled, blurred and added (reference
// §4.8). Left out unless some material both emits and glows (emission alone does not glow, as the original).
#include "gpu/DownscaleBlur.h"
#include "gpu/Uniforms.h"
#include "passes/PassRegistry.h"

namespace ppfx::deferred {

namespace {

void plan(const PlanContext& ctx, PassPlan& p) {
    if (!ctx.features.selfIllumination || !ctx.features.glow) {
        p.runs = false;
        p.reason = !ctx.features.glow ? "no material has a Glow factor above 0"
                                      : "no glowing material emits light (emissive colour or light map)";
        return;
    }
    if (passValue(ctx.def, "GlowFactor") == 0.0) {
        p.runs = false;
        p.reason = "GlowFactor is 0";
        return;
    }
    const auto [w, h] = DownscaleBlur::size(ctx.width, ctx.height, passValue(ctx.def, "GlowDownscale"));
    const GLenum f = ctx.renderer.precision == GBufferPrecision::Half ? GL_RGBA16F : GL_RGBA32F;
    p.targets.push_back(targetSpec("Glow.A", w, h, f));
    p.targets.push_back(targetSpec("Glow.B", w, h, f));
    p.variants.push_back(ctx.def.hasFlag("NoDiscard") ? "NO_DISCARD" : "(plain)");
    p.gbufferReads = kReadRT3;
}

class GlowPass final : public DeferredPass {
public:
    GlowPass(DownscaleBlur blur, const gpu::Program& composite, float factor, bool blend)
        : blur_(std::move(blur)), composite_(composite), factor_(factor), blend_(blend) {}

    void render(FrameState& f) override {
        const GLuint blurred = blur_.run(f.targets.rt(3), f.emptyVao);
        f.targets.current().bindForDrawing();
        if (blend_) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
            glBlendEquation(GL_FUNC_ADD);
        }
        glUseProgram(composite_.get());
        bindTexture(composite_, "uBlur", 0, blurred);
        setUniform(composite_, "uGlowFactor", factor_);
        setUniform(composite_, "uImageSize", glm::vec2(f.targets.width(), f.targets.height()));
        drawFullscreen(f);
        glDisable(GL_BLEND);
    }

private:
    DownscaleBlur blur_;
    const gpu::Program& composite_;
    float factor_;
    bool blend_;
};

std::unique_ptr<DeferredPass> create(PassSetup& s) {
    DownscaleBlur blur;
    const GLenum format = s.plan.precision == GBufferPrecision::Half ? GL_RGBA16F : GL_RGBA32F;
    if (!blur.create(s.plan.width, s.plan.height, passValue(s.def, "GlowDownscale"),
                     static_cast<int>(passValue(s.def, "GlowBlurPasses")), format, {}, s.shaders, s.diags)) {
        return nullptr;
    }
    Defines d;
    if (s.def.hasFlag("NoDiscard")) {
        d.emplace_back("NO_DISCARD", "1");
    }
    const gpu::Program* p = s.shaders.get("deferred/screen.vert", "deferred/GlowComposite.frag", d, s.diags);
    if (p == nullptr) {
        return nullptr;
    }
    return std::make_unique<GlowPass>(std::move(blur), *p, static_cast<float>(passValue(s.def, "GlowFactor")),
                                      !s.def.hasFlag("NoBlending"));
}

} // namespace

void registerGlowPass(PassRegistry& r) {
    r.add({"Glow", plan, create});
}

} // namespace ppfx::deferred
