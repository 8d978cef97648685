// The plan stage of the deferred core: for a scene, a scene-renderer file and an image size, which passes run
// (and why the others do not), which shader variants they compile, and which targets they allocate with how
// much memory. Made on the CPU without GL, so `ppfx explain` answers before any GPU work and tests can check
// the culling rules directly.
#pragma once

#include "renderer/GBufferVariant.h"
#include "renderer/RendererFile.h"
#include "renderer/SceneFeatures.h"

#include <cstddef>
#include <string>
#include <vector>

namespace ppfx::deferred {

struct TargetSpec {
    std::string name; // "GBuffer.RT1", "HBAO.ao", ...
    int width = 0;
    int height = 0;
    std::string format; // "RGBA16F", ...
    std::size_t bytes = 0;
};

TargetSpec targetSpec(std::string name, int width, int height, unsigned internalFormat);

// Bits of PassPlan::gbufferReads.
enum GBufferRead : unsigned {
    kReadRT0 = 1u << 0,
    kReadRT1 = 1u << 1,
    kReadRT2 = 1u << 2,
    kReadRT3 = 1u << 3,
};

struct PassPlan {
    std::string type;
    const RendererPassDef* def = nullptr;
    bool enabled = true;               // as the scene-renderer file says
    bool runs = false;                 // enabled and needed by this scene
    std::string reason;                // why it does not run (empty when it runs)
    std::vector<std::string> variants; // shader variants it compiles, by name
    std::vector<TargetSpec> targets;   // its own targets
    unsigned gbufferReads = 0;         // GBufferRead bits
};

struct RenderRequest {
    int width = 0;
    int height = 0;
    std::vector<std::string> aovs; // GBuffer views to write (keeps their targets allocated)
};

struct RenderPlan {
    int width = 0;
    int height = 0;
    GBufferPrecision precision = GBufferPrecision::Half;
    SceneFeatures features;
    std::vector<PassPlan> passes;   // in the file's order, disabled ones included
    std::vector<TargetSpec> shared; // GBuffer targets, depth/stencil, the HDR ping-pong pair
    unsigned gbufferTargets = 0;    // GBufferRead bits of the GBuffer targets allocated

    [[nodiscard]] const PassPlan* find(std::string_view type) const;
    [[nodiscard]] bool runs(std::string_view type) const;
    [[nodiscard]] std::size_t totalBytes() const;
};

// What a pass's plan function sees.
struct PlanContext {
    const Scene& scene;
    const SceneFeatures& features;
    const RendererDef& renderer;
    const RendererPassDef& def;
    int width;
    int height;
    // The passes planned so far (earlier in the file), e.g. for "HDAO is off when HBAO runs".
    const std::vector<PassPlan>& earlier;
};

// Reads a float or integer parameter of a pass definition (every parameter of the catalogue has a value).
double passValue(const RendererPassDef& def, std::string_view name, int component = 0);

} // namespace ppfx::deferred
