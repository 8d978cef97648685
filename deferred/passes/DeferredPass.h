// The run-stage interface of a deferred pass and what it gets to work with. A pass is created once per plan
// (compiling its variants and allocating its own targets) and renders every frame. Passes know nothing of
// each other: they meet only in the FrameState's shared targets, in the order of the scene-renderer file.
#pragma once

#include "base/Diagnostic.h"
#include "gpu/CameraState.h"
#include "gpu/FrameTargets.h"
#include "gpu/SceneGpu.h"
#include "gpu/ShaderCache.h"
#include "renderer/RenderPlan.h"
#include "runtime/Registries.h"

#include <memory>
#include <string>

namespace ppfx::deferred {

struct FrameState {
    const Scene& scene;
    const SceneGpu& gpu;
    const CameraState& camera;
    FrameTargets& targets;
    const runtime::FrameTime& time;
    GLuint emptyVao; // bound for fullscreen triangles (the vertex shader makes the positions)
    bool firstFrame = true;
};

// Draws one fullscreen triangle with shaders/deferred/screen.vert.
void drawFullscreen(const FrameState& f);

class DeferredPass {
public:
    virtual ~DeferredPass() = default;
    virtual void render(FrameState& frame) = 0;
    // One line on what the last frame did (measured values), for `ppfx render` and the viewer; may be empty.
    [[nodiscard]] virtual std::string summary() const { return {}; }
};

struct PassSetup {
    const Scene& scene;
    const RenderPlan& plan;
    const PassPlan& pass;
    const RendererPassDef& def;
    ShaderCache& shaders;
    Diagnostics& diags;
};

} // namespace ppfx::deferred
