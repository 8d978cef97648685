// What the GL tests share: one EGL context per test executable, and running a chain on an in-memory image.
#pragma once

#include "format/SearchPaths.h"
#include "gpu/EglContext.h"
#include "image/Image.h"
#include "plan/ChainPlan.h"
#include "reference/RefImage.h"
#include "runtime/ChainInstance.h"
#include "runtime/Registries.h"

#include <gtest/gtest.h>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::test {

gpu::EglContext& glContext(); // created on first use; the test fails if no context can be made
const runtime::Registries& registries();
format::SearchPaths searchPaths();

struct ChainRun {
    image::Image output;     // top-down, as a file would hold it
    reference::RefImage ref; // the same, bottom-up RGBA double (for comparisons with references)
    plan::ChainPlan plan;
    std::vector<runtime::PassReport> reports;
    std::unique_ptr<runtime::ChainInstance> instance;
    std::string diagnostics;
};

// Runs chain files on input. The output is read back in the last pass's working space (no egress conversion)
// as U8 for 8-bit chains and F32 for float chains, so values are exactly what the chain stored.
// dither: the output rule's dither of 8-bit targets (plan::PlanOptions::dither); fuse: per-pixel passes in
// one program (plan::PlanOptions::fuse).
std::optional<ChainRun> runChain(const std::vector<std::string>& chainFiles, const image::Image& input,
                                 const runtime::FrameTime& time = {}, int channels = 4, bool dither = true,
                                 bool fuse = true);

// The same for a chain already loaded (tests that edit a LoadedChain, e.g. to run a prefix of it).
std::optional<ChainRun> runLoadedChain(runtime::LoadedChain chain, const image::Image& input,
                                       const runtime::FrameTime& time = {}, int channels = 4,
                                       bool dither = true, bool fuse = true);

// True when no channel of any pixel is NaN or Inf.
bool allFinite(const reference::RefImage& img);

// Deterministic test pictures: smooth ramps, hard edges and hashed noise; values in [lo, hi].
image::Image makePattern(int w, int h, int channels, image::PixelType type, double lo = 0.0, double hi = 1.0,
                         unsigned seed = 1);

// Writes a chain with one pass per material path into dir and returns its path.
std::string writeChain(const std::string& dir, const std::string& name, const std::string& format,
                       const std::vector<std::string>& materials);

} // namespace ppfx::test
