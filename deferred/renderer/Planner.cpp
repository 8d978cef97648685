#include "renderer/Planner.h"

#include "gpu/FrameTargets.h"

namespace ppfx::deferred {

RenderPlan planRender(const Scene& scene, const RendererDef& renderer, const RenderRequest& request,
                      const PassRegistry& passes) {
    RenderPlan plan;
    plan.width = request.width;
    plan.height = request.height;
    plan.precision = renderer.precision;
    plan.features = analyseScene(scene);
    for (const RendererPassDef& def : renderer.passes) {
        PassPlan p;
        p.type = def.type->name;
        p.def = &def;
        p.enabled = def.enabled;
        const PassImplementation* impl = passes.find(p.type);
        if (!def.enabled) {
            p.reason = "disabled in the scene-renderer file";
        } else if (impl == nullptr) {
            p.reason = "no implementation of this pass type in this build";
        } else {
            const PlanContext ctx{scene,         plan.features,  renderer,   def,
                                  request.width, request.height, plan.passes};
            p.runs = true;
            impl->plan(ctx, p);
        }
        plan.passes.push_back(std::move(p));
    }
    unsigned reads = 0;
    for (const PassPlan& p : plan.passes) {
        if (p.runs && p.type != "GBuffer") {
            reads |= p.gbufferReads;
        }
    }
    if (plan.features.environment) {
        reads |= kReadRT1; // the background is drawn where the depth is 0
    }
    for (const std::string& aov : request.aovs) {
        if (const GBufferView* v = findGBufferView(aov)) {
            reads |= 1u << v->target;
        }
    }
    plan.gbufferTargets = reads;
    const GLenum f = gbufferFormat(plan.precision);
    for (int i = 0; i < 4; ++i) {
        if ((reads & (1u << i)) != 0) {
            plan.shared.push_back(targetSpec("GBuffer.RT" + std::to_string(i), plan.width, plan.height, f));
        }
    }
    plan.shared.push_back(targetSpec("GBuffer.DepthStencil", plan.width, plan.height, GL_DEPTH24_STENCIL8));
    plan.shared.push_back(targetSpec("Image.A", plan.width, plan.height, f));
    plan.shared.push_back(targetSpec("Image.B", plan.width, plan.height, f));
    return plan;
}

} // namespace ppfx::deferred
