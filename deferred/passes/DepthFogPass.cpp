// DepthFog: fog over the image by linear view depth (reference §4.12). The far distance is the camera's
// (deferred/gpu/CameraState.h), so fog with an infinite projection still ends at the scene's far side.
#include "gpu/Uniforms.h"
#include "passes/PassRegistry.h"

#include <limits>

namespace ppfx::deferred {

namespace {

Defines definesFor(const RendererPassDef& def) {
    const auto it = def.choices.find("Mode");
    const std::string mode = it != def.choices.end() ? it->second : "Exponential";
    if (mode == "Linear") {
        return {{"FOG_LINEAR", "1"}};
    }
    if (mode == "Exponential2") {
        return {{"FOG_EXP2", "1"}};
    }
    return {{"FOG_EXP", "1"}};
}

void plan(const PlanContext& ctx, PassPlan& p) {
    const double alpha = passValue(ctx.def, "FogColor", 3);
    const bool blend = !ctx.def.hasFlag("DisableBlending");
    if (blend && !(passValue(ctx.def, "FogColor", 0) > 0.0 || passValue(ctx.def, "FogColor", 1) > 0.0 ||
                   passValue(ctx.def, "FogColor", 2) > 0.0 || alpha > 0.0)) {
        p.runs = false;
        p.reason = "FogColor is (0, 0, 0, 0): blending it changes nothing";
        return;
    }
    p.variants.push_back(definesText(definesFor(ctx.def)));
    p.gbufferReads = kReadRT1;
}

class DepthFogPass final : public DeferredPass {
public:
    DepthFogPass(const gpu::Program& p, const RendererPassDef& def)
        : program_(p), blend_(!def.hasFlag("DisableBlending")) {
        colour_ = {passValue(def, "FogColor", 0), passValue(def, "FogColor", 1),
                   passValue(def, "FogColor", 2), passValue(def, "FogColor", 3)};
        start_ = static_cast<float>(passValue(def, "FogStart"));
        end_ = static_cast<float>(passValue(def, "FogEnd"));
        density_ = static_cast<float>(passValue(def, "FogDensity"));
    }

    void render(FrameState& f) override {
        f.targets.current().bindForDrawing();
        if (blend_) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            glBlendEquation(GL_FUNC_ADD);
        } else {
            glDisable(GL_BLEND);
        }
        glUseProgram(program_.get());
        bindTexture(program_, "uRT1", 0, f.targets.rt(1));
        setUniform(program_, "uFogColour", colour_);
        setUniform(program_, "uFogStart", start_);
        setUniform(program_, "uFogEnd", end_);
        setUniform(program_, "uFogDensity", density_);
        setUniform(program_, "uFar", f.camera.zFar);
        setUniform(program_, "uFloatMax", std::numeric_limits<float>::max());
        drawFullscreen(f);
        glDisable(GL_BLEND);
    }

private:
    const gpu::Program& program_;
    bool blend_;
    glm::vec4 colour_{0.0f};
    float start_ = 0.0f;
    float end_ = 1.0f;
    float density_ = 1.0f;
};

std::unique_ptr<DeferredPass> create(PassSetup& s) {
    const gpu::Program* p =
        s.shaders.get("deferred/screen.vert", "deferred/DepthFog.frag", definesFor(s.def), s.diags);
    if (p == nullptr) {
        return nullptr;
    }
    return std::make_unique<DepthFogPass>(*p, s.def);
}

} // namespace

void registerDepthFogPass(PassRegistry& r) {
    r.add({"DepthFog", plan, create});
}

} // namespace ppfx::deferred
