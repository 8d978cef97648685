// The measuring half of the work-precision report: one effect chain in one TextureFormat on every input, on
// the current GL context. Per run it records the error of the GPU against ChainReference (the working space
// of the last pass and the 8-bit sRGB output a PNG would get) and the frame's cost: the median over
// repetitions, after warm-up frames, of a GL_TIME_ELAPSED query around the frame and of the wall time
// between two glFinish calls.
#pragma once

#include "accuracy/AccuracyInput.h"
#include "accuracy/ErrorMetrics.h"
#include "base/Diagnostic.h"
#include "format/SearchPaths.h"
#include "format/TextureFormat.h"
#include "gpu/GlObject.h"
#include "reference/Reference.h"
#include "runtime/Registries.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ppfx::accuracy {

struct RunSettings {
    int reps = 5;   // timed frames per run
    int warmup = 2; // untimed frames before them (the first also gives the pixels that are compared)
    runtime::FrameTime time;
    bool fuse = true; // consecutive per-pixel passes in one program (plan::PlanOptions::fuse)
};

struct RunRecord {
    std::string effect;
    format::TextureFormat format = format::TextureFormat::R8G8B8;
    std::string input;
    std::string inputType; // "uint8 srgb", "half linear", ...
    int width = 0;
    int height = 0;
    int passes = 0; // material passes
    int steps = 0;  // plan steps (passes plus ingest, convert, egress)
    ErrorMetrics error;
    double gpuMs = 0.0;  // median GL_TIME_ELAPSED of the frame
    double wallMs = 0.0; // median wall time of the frame between glFinish calls
    int reps = 0;
};

class AccuracyRunner {
public:
    AccuracyRunner(const runtime::Registries& registries, const reference::ReferenceRegistry& references,
                   format::SearchPaths paths, RunSettings settings);
    ~AccuracyRunner();
    AccuracyRunner(const AccuracyRunner&) = delete;
    AccuracyRunner& operator=(const AccuracyRunner&) = delete;

    // Uploads the inputs (all of one size) once for every later run.
    void setInputs(const std::vector<AccuracyInput>& inputs);

    // Loads the chain, puts every pass into `format`, and measures it on every input; appends one record per
    // input. False after reporting errors (the chain does not load or compile, a pass has no reference).
    bool runEffect(const std::string& effect, const std::string& chainFile, format::TextureFormat format,
                   std::vector<RunRecord>& out, Diagnostics& diags);

private:
    struct Uploaded {
        const AccuracyInput* input = nullptr;
        gpu::TextureHandle texture;
        reference::RefImage ref; // the same pixels as the reference sees them
    };
    const runtime::Registries& registries_;
    const reference::ReferenceRegistry& references_;
    format::SearchPaths paths_;
    RunSettings settings_;
    std::vector<Uploaded> inputs_;
    gpu::QueryHandle query_;
};

} // namespace ppfx::accuracy
