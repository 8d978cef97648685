#include "passes/PassRegistry.h"

namespace ppfx::deferred {

void PassRegistry::add(PassImplementation impl) {
    std::string key = impl.type;
    passes_[key] = std::move(impl);
}

const PassImplementation* PassRegistry::find(std::string_view type) const {
    auto it = passes_.find(type);
    return it == passes_.end() ? nullptr : &it->second;
}

PassRegistry builtinPasses() {
    PassRegistry r;
    registerGBufferPass(r);
    registerAoPasses(r);
    registerAmbientPass(r);
    registerLightingPass(r);
    registerEndHdrPass(r);
    registerGBufferDebugPass(r);
    registerDepthFogPass(r);
    registerGlowPass(r);
    registerGodRaysPass(r);
    registerEdgeAaPass(r);
    registerDofPass(r);
    return r;
}

void drawFullscreen(const FrameState& f) {
    glBindVertexArray(f.emptyVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

} // namespace ppfx::deferred
