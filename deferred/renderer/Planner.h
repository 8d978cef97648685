// planRender: the plan stage's entry point (see RenderPlan.h).
#pragma once

#include "passes/PassRegistry.h"
#include "renderer/RenderPlan.h"

namespace ppfx::deferred {

RenderPlan planRender(const Scene& scene, const RendererDef& renderer, const RenderRequest& request,
                      const PassRegistry& passes);

} // namespace ppfx::deferred
