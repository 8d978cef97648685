// The pass implementations, by the catalogue's type names: each pass file registers its plan function (does
// it run for this scene, which variants, which targets) and its factory. Adding a pass type means one file
// here and one catalogue entry; the renderer has no switch over pass types.
#pragma once

#include "passes/DeferredPass.h"

#include <functional>
#include <map>
#include <string>

namespace ppfx::deferred {

struct PassImplementation {
    std::string type;
    // Fills runs/reason/variants/targets/gbufferReads; the caller has set type, def and enabled. Called
    // only for enabled passes.
    std::function<void(const PlanContext&, PassPlan&)> plan;
    // Returns nullptr after reporting errors (shader compile failures).
    std::function<std::unique_ptr<DeferredPass>(PassSetup&)> create;
};

class PassRegistry {
public:
    void add(PassImplementation impl);
    [[nodiscard]] const PassImplementation* find(std::string_view type) const;

private:
    std::map<std::string, PassImplementation, std::less<>> passes_;
};

// Every pass type of the catalogue.
PassRegistry builtinPasses();

// Registration functions, one per pass file.
void registerGBufferPass(PassRegistry& r);
void registerAmbientPass(PassRegistry& r);
void registerLightingPass(PassRegistry& r);
void registerEndHdrPass(PassRegistry& r);
void registerGBufferDebugPass(PassRegistry& r);
void registerAoPasses(PassRegistry& r); // HBAO and HDAO
void registerDepthFogPass(PassRegistry& r);
void registerGlowPass(PassRegistry& r);
void registerGodRaysPass(PassRegistry& r);
void registerEdgeAaPass(PassRegistry& r);
void registerDofPass(PassRegistry& r);

} // namespace ppfx::deferred
