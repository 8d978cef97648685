// The instantiate and run stages of the deferred core: a planned scene on a current GL context. create()
// uploads the scene, allocates the targets of the plan and compiles every variant it names (so shader errors
// come before any frame); renderFrame() runs the passes in the file's order. The image after the last pass
// stays in a texture for the .pp chains, the output file or the viewer.
#pragma once

#include "passes/PassRegistry.h"
#include "renderer/Planner.h"

#include <memory>
#include <optional>

namespace ppfx::deferred {

struct PassTiming {
    std::string type;
    double milliseconds = 0.0; // GPU time (timer query)
    double wallMilliseconds = 0.0; // CPU wall time of the pass including the wait (profiling only, else 0)
};

class SceneRenderer {
public:
    // captureHdr: keep a copy of the image as it enters EndHDR (for --hdr); without an EndHDR pass the final
    // image is the HDR one.
    // The scene must outlive the renderer; the renderer definition is copied (the plan points into it).
    static std::unique_ptr<SceneRenderer> create(const Scene& scene, RendererDef renderer,
                                                 const RenderRequest& request,
                                                 const format::SearchPaths& paths, const PassRegistry& passes,
                                                 bool captureHdr, Diagnostics& diags);
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    void renderFrame(const CameraState& camera, const runtime::FrameTime& time);
    // Profiling waits for the GPU before and after every pass, so each pass's time is its own: deferred
    // renderers such as llvmpipe otherwise run a pass's work at the next flush and the timer queries charge
    // it to a later pass. Costs the overlap between passes; off by default.
    void setProfiling(bool on) { profiling_ = on; }

    [[nodiscard]] const RenderPlan& plan() const { return plan_; }
    [[nodiscard]] const RenderTarget& image() const;    // the result of the last frame
    [[nodiscard]] const RenderTarget* hdrImage() const; // the capture, when asked for
    [[nodiscard]] const FrameTargets& targets() const { return *targets_; }
    [[nodiscard]] const std::vector<PassTiming>& timings() const { return timings_; }
    [[nodiscard]] std::vector<std::pair<std::string, std::string>> summaries() const;
    [[nodiscard]] const ShaderCache& shaders() const { return shaders_; }
    // Whether the image after the last pass is display-encoded (EndHDR ran with gamma correction).
    [[nodiscard]] bool displayEncoded() const { return displayEncoded_; }

private:
    void drawBackground(const CameraState& camera);
    SceneRenderer(const Scene& scene, std::unique_ptr<RendererDef> def, const format::SearchPaths& paths,
                  bool gammaCorrection);

    const Scene& scene_;
    std::unique_ptr<RendererDef> def_; // stable address: plan_'s passes point into it
    RenderPlan plan_;
    ShaderCache shaders_;
    SceneGpu gpu_;
    std::unique_ptr<FrameTargets> targets_;
    std::vector<std::pair<std::string, std::unique_ptr<DeferredPass>>> passes_;
    gpu::VertexArrayHandle emptyVao_;
    const gpu::Program* background_ = nullptr; // when the scene has an environment
    std::vector<gpu::QueryHandle> queries_;
    std::vector<PassTiming> timings_;
    std::optional<RenderTarget> hdrCapture_;
    bool captureHdr_ = false;
    bool displayEncoded_ = false;
    bool firstFrame_ = true;
    bool profiling_ = false;
};

// The camera a render uses: the scene's camera `index` (-1: the first, or the default framing when the
// scene has none). Reports PPD030 for an index out of range.
std::optional<SceneCamera> chooseCamera(const Scene& scene, int index, float aspect, Diagnostics& diags);

} // namespace ppfx::deferred
