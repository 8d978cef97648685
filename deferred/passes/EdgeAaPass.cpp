// EdgeAA: anti-aliasing along depth and normal edges (reference §4.13). Reads the current image, writes the
// other one. The minimum depth gradient follows the GBuffer precision as the original (FP16 1e-3, FP32 1e-5).
#include "gpu/Uniforms.h"
#include "passes/PassRegistry.h"

namespace ppfx::deferred {

namespace {

Defines definesFor(const RendererPassDef& def) {
    Defines d;
    if (def.hasFlag("MoreSamples")) {
        d.emplace_back("MORE_SAMPLES", "1");
    }
    if (def.hasFlag("ShowEdgesOnly")) {
        d.emplace_back("SHOW_EDGES_ONLY", "1");
    } else if (def.hasFlag("ShowEdges")) {
        d.emplace_back("SHOW_EDGES", "1");
    }
    return d;
}

void plan(const PlanContext& ctx, PassPlan& p) {
    const bool show = ctx.def.hasFlag("ShowEdges") || ctx.def.hasFlag("ShowEdgesOnly");
    if (!show && passValue(ctx.def, "WeightScale") == 0.0) {
        p.runs = false;
        p.reason = "WeightScale is 0: every pixel would be copied";
        return;
    }
    p.variants.push_back(definesText(definesFor(ctx.def)));
    p.gbufferReads = kReadRT1;
}

class EdgeAaPass final : public DeferredPass {
public:
    EdgeAaPass(const gpu::Program& p, float weightScale, float minGradient)
        : program_(p), weightScale_(weightScale), minGradient_(minGradient) {}

    void render(FrameState& f) override {
        f.targets.other().bindForDrawing();
        glDisable(GL_BLEND);
        glUseProgram(program_.get());
        bindTexture(program_, "uImage", 0, f.targets.current().texture.get());
        bindTexture(program_, "uRT1", 1, f.targets.rt(1));
        setUniform(program_, "uWeightScale", weightScale_);
        setUniform(program_, "uMinGradient", minGradient_);
        drawFullscreen(f);
        f.targets.swap();
    }

private:
    const gpu::Program& program_;
    float weightScale_;
    float minGradient_;
};

std::unique_ptr<DeferredPass> create(PassSetup& s) {
    const gpu::Program* p =
        s.shaders.get("deferred/screen.vert", "deferred/EdgeAA.frag", definesFor(s.def), s.diags);
    if (p == nullptr) {
        return nullptr;
    }
    const float minGradient = s.plan.precision == GBufferPrecision::Half ? 1e-3f : 1e-5f;
    return std::make_unique<EdgeAaPass>(*p, static_cast<float>(passValue(s.def, "WeightScale")), minGradient);
}

} // namespace

void registerEdgeAaPass(PassRegistry& r) {
    r.add({"EdgeAA", plan, create});
}

} // namespace ppfx::deferred
