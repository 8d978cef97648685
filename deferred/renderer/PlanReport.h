// The plan of a render in words and as JSON, for `ppfx render --explain` and `ppfx render --plan-only`:
// passes run and left out with the reason, the shader variants, the targets with their memory, and after a
// frame the variants actually compiled, the GPU time per pass and what each pass measured.
#pragma once

#include "renderer/RenderPlan.h"
#include "renderer/SceneRenderer.h"

#include <string>

namespace ppfx::deferred {

// renderer may be null (plan only, no GPU).
std::string planReportText(const RenderPlan& plan, const SceneRenderer* renderer);
std::string planReportJson(const RenderPlan& plan, const SceneRenderer* renderer);

} // namespace ppfx::deferred
