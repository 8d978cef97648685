// The work-precision diagram of the report: a log-log scatter of error against run time, one point per effect
// and format (a colour and marker per format, a legend), decades labelled, and the limits drawn as
// dashed lines. Drawn on a Canvas, written with the project's image writer.
#pragma once

#include "accuracy/AccuracySummary.h"
#include "image/Image.h"

#include <string>
#include <vector>

namespace ppfx::accuracy {

struct PlotOptions {
    std::string title;
    std::string subtitle;
    int width = 960;
    int height = 640;
};

// x: the median wall time (ms); y: the worst max relative error. Errors below 1e-9 (0 included) sit on the
// bottom axis.
image::Image renderWorkPrecisionPlot(const std::vector<EffectFormatSummary>& points,
                                     const PlotOptions& options);

// A decade's tick label: "1", "10", "0.1", "0.01", "1e-3", ...
std::string decadeLabel(int exponent);

} // namespace ppfx::accuracy
