// The report's aggregation: the runs of one effect in one format over all inputs become one row (the worst
// error of any input, the median time over inputs), held to the limits, and the cheapest format that
// meets a given error.
#pragma once

#include "accuracy/AccuracyRunner.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::accuracy {

struct EffectFormatSummary {
    std::string effect;
    format::TextureFormat format = format::TextureFormat::R8G8B8;
    ErrorMetrics worst;     // each measure's worst over the inputs (PSNR: the lowest)
    std::string worstInput; // the input with the largest max relative error
    std::string worstLsbInput;
    double wallMs = 0.0; // median over the inputs of each run's median
    double gpuMs = 0.0;
    int inputs = 0;
    bool meetsLimit = false;
};

// One summary per (effect, format) in the order the records first name them.
std::vector<EffectFormatSummary> summarize(const std::vector<RunRecord>& records);

// The limits of the issue: 8-bit formats within 1 LSB of the reference on the 8-bit output; half within
// 1e-3 and float within 1e-5 relative (max |d| / max(1, |ref|)) in the working space.
std::string limitText(format::TextureFormat f);
bool meetsLimit(format::TextureFormat f, const ErrorMetrics& e);
// The measure the limit is about, for tables: lsb8 for 8-bit formats, maxRel otherwise.
double limitMeasure(format::TextureFormat f, const ErrorMetrics& e);
// The relative error in the working space that counts a sample as beyond the limit: 1/255 (one step of an
// 8-bit target) for 8-bit formats, else the format's relative limit.
double relativeThreshold(format::TextureFormat f);

// The format of lowest median wall time whose worst max relative error is at most maxError; nullopt when
// none is.
std::optional<EffectFormatSummary> cheapestFormat(const std::vector<EffectFormatSummary>& summaries,
                                                  const std::string& effect, double maxError);

} // namespace ppfx::accuracy
