// Instantiate and run stages: a loaded chain on a current GL context. create() compiles every program (so
// shader errors surface before any pixel work) and loads textures; prepare() plans targets for an input size;
// run() renders one frame. Several instances may live on one context or on several contexts in one process.
#pragma once

#include "format/SearchPaths.h"
#include "gpu/GlObject.h"
#include "gpu/Program.h"
#include "image/Image.h"
#include "plan/ChainPlan.h"
#include "runtime/ChainLoader.h"
#include "runtime/Registries.h"

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::runtime {

// The values a pass ran with in its last frame, for explain and the viewer.
struct PassReport {
    std::string name;
    std::string material;
    std::string fragmentShader;
    std::string vertexShader;
    std::vector<std::pair<std::string, std::string>> defines;
    std::string className;
    bool sourceRect = false;
    bool sceneRect = false;
    std::vector<std::pair<std::string, std::vector<double>>> uniforms; // name -> values actually set
    std::vector<std::pair<std::string, std::string>> textures;         // sampler -> what was bound
    // The runtime's output rule wraps the shader (false: the shader has not exactly one vec4 output, so its
    // values reach the target raw).
    bool outputRule = false;
    int step = -1;       // the plan step that ran it (-1: left out by the plan)
    int fusedStage = -1; // its place in that step's fused program (-1: the step runs it alone)
    std::string leftOut; // not empty: the pass did not run this frame, and why
};

class ChainInstance {
public:
    // The GL context must be current. Reports shader (PPS*), texture (PPI*, PPM013) and binding (PPS008/9)
    // errors.
    static std::unique_ptr<ChainInstance> create(LoadedChain chain, const Registries& registries,
                                                 const format::SearchPaths& paths, std::uint64_t seed,
                                                 Diagnostics& diags);
    ~ChainInstance();
    ChainInstance(const ChainInstance&) = delete;
    ChainInstance& operator=(const ChainInstance&) = delete;

    // Plans for an input of this size and encoding and allocates the targets (kept when the plan is
    // unchanged).
    bool prepare(int width, int height, image::Encoding inputEncoding, const plan::PlanOptions& options,
                 Diagnostics& diags);
    [[nodiscard]] const plan::ChainPlan& plan() const { return plan_; }
    [[nodiscard]] const LoadedChain& chain() const { return chain_; }
    [[nodiscard]] LoadedChain& chain() { return chain_; }
    [[nodiscard]] std::vector<plan::PassSampling> sampling() const;
    // Per pass, after prepare(): why it does not run in the program of the pass before it (empty when it may;
    // whether it does is the plan's: the size, format and neighbours decide).
    [[nodiscard]] const std::vector<std::string>& fusionNotes() const { return fusionNotes_; }

    // Renders one frame from the uploaded input (a GL_TEXTURE_2D of the prepared size) and reads the result
    // back with the given channel count (3 or 4) and pixel type.
    std::optional<image::Image> run(GLuint input, const FrameTime& time, int outChannels,
                                    image::PixelType outType, image::Encoding outEncoding,
                                    Diagnostics& diags);
    // Renders without reading back; returns the GL texture holding the result (for the viewer and tests).
    GLuint render(GLuint input, const FrameTime& time, Diagnostics& diags);

    [[nodiscard]] const std::vector<PassReport>& reports() const { return reports_; }

    // Profiling waits for the GPU around every step of render(), so each step's time is its own (the viewer's
    // per-pass times; deferred renderers such as llvmpipe would otherwise charge work to later steps).
    void setProfiling(bool on) { profiling_ = on; }
    // A bypassed pass copies its input into its target instead of running (the viewer's pass switch). Needs a
    // plan without fusion (PlanOptions::fuse false, as the viewer's): a pass fused after another is not its
    // own step, and is not bypassed.
    void setBypassed(std::size_t pass, bool bypassed) {
        bypassed_.resize(std::max(bypassed_.size(), pass + 1), false);
        bypassed_[pass] = bypassed;
    }
    [[nodiscard]] bool bypassed(std::size_t pass) const { return pass < bypassed_.size() && bypassed_[pass]; }
    // Called after each step of render() with the step's index and the GL texture it wrote (width x height),
    // before a later step may reuse that target: `ppfx explain --check-finite` reads every step's output.
    using StepObserver = std::function<void(std::size_t step, GLuint texture, int width, int height)>;
    void setStepObserver(StepObserver observer) { observer_ = std::move(observer); }
    // Wall milliseconds of each plan step in the last profiled frame (0 when not profiling).
    [[nodiscard]] const std::vector<double>& stepMilliseconds() const { return stepMs_; }

private:
    struct Impl;
    explicit ChainInstance(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
    LoadedChain chain_;
    plan::ChainPlan plan_;
    std::vector<PassReport> reports_;
    std::vector<std::string> fusionNotes_;
    bool profiling_ = false;
    std::vector<double> stepMs_;
    std::vector<bool> bypassed_;
    StepObserver observer_;
};

} // namespace ppfx::runtime
