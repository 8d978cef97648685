// Ambient: overwrites the image where the GBuffer has content (reference §4.3). Left out when it would write
// nothing but black: no ambient light and no self-illumination in the scene.
#include "gpu/Uniforms.h"
#include "passes/PassRegistry.h"

#include <algorithm>

namespace ppfx::deferred {

namespace {

// stencil: whether the GBuffer's stencil marks the covered pixels (neither pass has NoStencil); without it
// the shader tells the background by its depth 0 instead.
Defines definesFor(const RendererPassDef& def, const SceneFeatures& features, bool stencil) {
    Defines d;
    if (!def.hasFlag("NoAlbedo")) {
        d.emplace_back("ALBEDO", "1");
    }
    if (!def.hasFlag("NoAmbientOcclusion")) {
        d.emplace_back("AMBIENT_OCCLUSION", "1");
    }
    if (features.selfIllumination && !def.hasFlag("NoSelfIllumination")) {
        d.emplace_back("SELF_ILLUMINATION", "1");
    }
    if (!stencil) {
        d.emplace_back("NO_STENCIL", "1");
    }
    return d;
}

bool stencilUsable(const RendererPassDef& def, const RendererPassDef* gbuffer) {
    return !def.hasFlag("NoStencil") && gbuffer != nullptr && !gbuffer->hasFlag("NoStencil");
}

glm::vec3 ambientColour(const RendererPassDef& def) {
    return {passValue(def, "AmbientColor", 0), passValue(def, "AmbientColor", 1),
            passValue(def, "AmbientColor", 2)};
}

void plan(const PlanContext& ctx, PassPlan& p) {
    const glm::vec3 a = ambientColour(ctx.def);
    const bool black = a.r <= 0.0f && a.g <= 0.0f && a.b <= 0.0f;
    const Defines d = definesFor(ctx.def, ctx.features, stencilUsable(ctx.def, ctx.renderer.find("GBuffer")));
    const bool self =
        std::any_of(d.begin(), d.end(), [](const auto& x) { return x.first == "SELF_ILLUMINATION"; });
    if (black && !self) {
        p.runs = false;
        p.reason = "AmbientColor is black and nothing in the scene is self-illuminated";
        return;
    }
    p.variants.push_back(definesText(d));
    for (const auto& x : d) {
        p.gbufferReads |= x.first == "SELF_ILLUMINATION" ? kReadRT3
                          : x.first == "NO_STENCIL"      ? kReadRT1
                                                         : kReadRT0;
    }
}

class AmbientPass final : public DeferredPass {
public:
    AmbientPass(const gpu::Program& program, glm::vec3 colour, bool stencil)
        : program_(program), colour_(colour), stencil_(stencil) {}

    void render(FrameState& f) override {
        f.targets.current().bindForDrawing();
        glDisable(GL_BLEND);
        if (stencil_) {
            glEnable(GL_STENCIL_TEST);
            glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
            glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        }
        glUseProgram(program_.get());
        setUniform(program_, "uAmbientColour", colour_);
        bindTexture(program_, "uRT0", 0, f.targets.rt(0));
        bindTexture(program_, "uRT3", 1, f.targets.rt(3));
        bindTexture(program_, "uRT1", 2, f.targets.rt(1));
        drawFullscreen(f);
        glDisable(GL_STENCIL_TEST);
    }

private:
    const gpu::Program& program_;
    glm::vec3 colour_;
    bool stencil_;
};

std::unique_ptr<DeferredPass> create(PassSetup& s) {
    const PassPlan* gbuffer = s.plan.find("GBuffer");
    const bool stencil = stencilUsable(s.def, gbuffer != nullptr ? gbuffer->def : nullptr);
    const gpu::Program* p = s.shaders.get("deferred/screen.vert", "deferred/Ambient.frag",
                                          definesFor(s.def, s.plan.features, stencil), s.diags);
    if (p == nullptr) {
        return nullptr;
    }
    return std::make_unique<AmbientPass>(*p, ambientColour(s.def), stencil);
}

} // namespace

void registerAmbientPass(PassRegistry& r) {
    r.add({"Ambient", plan, create});
}

} // namespace ppfx::deferred
