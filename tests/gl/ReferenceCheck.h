// Holding a material to its float64 reference: run it as a one-pass chain on a test pattern, run its
// registered reference on the same input, compare every pixel under the tolerance kept as data in
// tests/data/tolerances/.
#pragma once

#include "reference/RefImage.h"
#include "runtime/ChainLoader.h"
#include "runtime/Registries.h"

#include <gtest/gtest.h>
#include <ostream>
#include <string>
#include <vector>

namespace ppfx::test {

struct Tolerance {
    double maxAbs = 0;
    double relative = 0;
    std::string why;
};

// From tests/data/tolerances/*.csv (material,format,max_abs,relative,why; '*' = any material).
Tolerance toleranceFor(const std::string& material, const std::string& format);

struct ReferenceCase {
    std::string material;  // file stem under materials/PostProcess/, e.g. "ColorSepia"
    std::string format;    // R8G8B8, R8G8B8A8, R16G16B16A16F, R32G32B32A32F
    std::string className; // Pass/@Class, if any
    std::vector<std::string>
        overrides; // parameter elements put inside the Pass, e.g. <Float Name="Desat">0.2</Float>
    int width = 37;
    int height = 23;
    double lo =
        0.0; // input pattern range; float formats default to [-0.5, 2.5] when lo == hi == 0 is not set
    double hi = 1.0;
    bool floatRangeDefault = true; // float formats use [-0.5, 2.5] unless false
    runtime::FrameTime time = {0.73, 1.0 / 25.0, 18, 5};
};

struct ReferenceResult {
    double worst = 0;  // largest absolute difference seen
    long failures = 0; // channels beyond the tolerance
};

// Runs the case (adding GoogleTest failures for the first mismatches) and prints "[  error   ] ..." with the
// worst error and the limit, so test logs double as a precision record.
ReferenceResult checkAgainstReference(const ReferenceCase& c);

// Compares one pass's GPU output (bottom-up RGBA, as ChainRun::ref) with its reference run on the given
// source and scene, with the pass's own parameter values (after its class's pushes and this frame's updates).
ReferenceResult checkPass(const runtime::LoadedPass& pass, const std::string& format,
                          const reference::RefImage& source, const reference::RefImage& scene,
                          const reference::RefImage& gpu, std::uint64_t seed);

// The four chain formats.
const std::vector<std::string>& allFormats();

// A material in one format: the parameter of the families' "every material in every format" tests.
struct MaterialFormat {
    std::string material;
    std::string format;
};
void PrintTo(const MaterialFormat& c, std::ostream* os);
// Every material of the list in every format, formats outermost.
std::vector<MaterialFormat> materialFormatCases(const std::vector<std::string>& materials);
// A test-name suffix: "ColorSepia_R8G8B8".
std::string materialFormatName(const ::testing::TestParamInfo<MaterialFormat>& info);

} // namespace ppfx::test
