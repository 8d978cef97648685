// GBufferDebug: replaces the image with one GBuffer view (the View choice), for looking at what the GBuffer
// pass wrote.
#include "gpu/Uniforms.h"
#include "passes/PassRegistry.h"

namespace ppfx::deferred {

namespace {

const GBufferView& viewOf(const RendererPassDef& def) {
    const auto it = def.choices.find("View");
    const GBufferView* v = it != def.choices.end() ? findGBufferView(it->second) : nullptr;
    return v != nullptr ? *v : gbufferViews().front();
}

void plan(const PlanContext& ctx, PassPlan& p) {
    const GBufferView& v = viewOf(ctx.def);
    p.variants.push_back("VIEW_" + v.name);
    p.gbufferReads = (1u << v.target) | (v.name == "Normals" ? kReadRT1 : 0u);
}

class GBufferDebugPass final : public DeferredPass {
public:
    GBufferDebugPass(const gpu::Program& p, int target) : program_(p), target_(target) {}
    void render(FrameState& f) override {
        f.targets.current().bindForDrawing();
        glDisable(GL_BLEND);
        glUseProgram(program_.get());
        bindTexture(program_, "uTarget", 0, f.targets.rt(target_));
        setUniform(program_, "uFar", f.camera.zFar);
        drawFullscreen(f);
    }

private:
    const gpu::Program& program_;
    int target_;
};

std::unique_ptr<DeferredPass> create(PassSetup& s) {
    const GBufferView& v = viewOf(s.def);
    const gpu::Program* p = s.shaders.get("deferred/screen.vert", "deferred/GBufferDebug.frag",
                                          {{"VIEW_" + v.name, "1"}}, s.diags);
    if (p == nullptr) {
        return nullptr;
    }
    return std::make_unique<GBufferDebugPass>(*p, v.target);
}

} // namespace

void registerGBufferDebugPass(PassRegistry& r) {
    r.add({"GBufferDebug", plan, create});
}

} // namespace ppfx::deferred
