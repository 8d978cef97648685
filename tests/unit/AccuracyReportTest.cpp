// The accuracy report's outputs without a GPU: aggregation over inputs and the limits, the cheapest
// format meeting an error, the CSV, the Markdown block that replaces only the generated part of a document,
// and the plot (decade labels, the canvas's text, one marker per point in its format's colour).
#include "accuracy/AccuracySummary.h"
#include "accuracy/Canvas.h"
#include "accuracy/ReportWriter.h"
#include "accuracy/WorkPrecisionPlot.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <sstream>

namespace {

using namespace ppfx;
using accuracy::RunRecord;
using format::TextureFormat;

RunRecord run(const std::string& effect, TextureFormat f, const std::string& input, double maxRel, double lsb,
              double ms) {
    RunRecord r;
    r.effect = effect;
    r.format = f;
    r.input = input;
    r.inputType = "uint8 srgb";
    r.width = 4;
    r.height = 3;
    r.passes = 1;
    r.steps = 1;
    r.error.maxAbs = maxRel;
    r.error.maxRel = maxRel;
    r.error.rmse = maxRel / 2;
    r.error.psnr = 60.0 - maxRel;
    r.error.lsb8 = lsb;
    r.wallMs = ms;
    r.gpuMs = ms / 2;
    r.reps = 3;
    return r;
}

std::vector<RunRecord> sampleRuns() {
    return {
        run("Blur", TextureFormat::R8G8B8, "a", 2e-3, 0.5, 1.0),
        run("Blur", TextureFormat::R8G8B8, "b", 3e-3, 1.5, 3.0), // beyond 1 LSB on input b
        run("Blur", TextureFormat::R16G16B16A16F, "a", 4e-4, 0.5, 2.0),
        run("Blur", TextureFormat::R16G16B16A16F, "b", 2e-4, 0.4, 4.0),
        run("Blur", TextureFormat::R32G32B32A32F, "a", 1e-7, 0.5, 5.0),
        run("Blur", TextureFormat::R32G32B32A32F, "b", 2e-5, 0.5, 7.0), // beyond 1e-5 on input b
    };
}

TEST(AccuracyReportTest, SummariesTakeTheWorstInputAndTheMedianTime) {
    const auto s = accuracy::summarize(sampleRuns());
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0].format, TextureFormat::R8G8B8);
    EXPECT_DOUBLE_EQ(s[0].worst.maxRel, 3e-3);
    EXPECT_DOUBLE_EQ(s[0].worst.lsb8, 1.5);
    EXPECT_EQ(s[0].worstLsbInput, "b");
    EXPECT_DOUBLE_EQ(s[0].wallMs, 2.0);
    EXPECT_DOUBLE_EQ(s[0].worst.psnr, 60.0 - 3e-3);
    EXPECT_EQ(s[0].inputs, 2);
    EXPECT_FALSE(s[0].meetsLimit); // 1.5 LSB
    EXPECT_TRUE(s[1].meetsLimit);  // 4e-4 <= 1e-3
    EXPECT_EQ(s[1].worstInput, "a");
    EXPECT_FALSE(s[2].meetsLimit); // 2e-5 > 1e-5
    EXPECT_EQ(s[2].worstInput, "b");
}

TEST(AccuracyReportTest, CheapestFormatMeetingAnError) {
    const auto s = accuracy::summarize(sampleRuns());
    auto best = accuracy::cheapestFormat(s, "Blur", 4e-3);
    ASSERT_TRUE(best);
    EXPECT_EQ(best->format, TextureFormat::R8G8B8); // 2 ms, the fastest that meets 4e-3
    best = accuracy::cheapestFormat(s, "Blur", 1e-3);
    ASSERT_TRUE(best);
    EXPECT_EQ(best->format, TextureFormat::R16G16B16A16F);
    best = accuracy::cheapestFormat(s, "Blur", 1e-4);
    ASSERT_TRUE(best);
    EXPECT_EQ(best->format, TextureFormat::R32G32B32A32F);
    EXPECT_FALSE(accuracy::cheapestFormat(s, "Blur", 1e-6));
    EXPECT_FALSE(accuracy::cheapestFormat(s, "Other", 1.0));
}

TEST(AccuracyReportTest, CsvHasAHeaderAndOneRowPerRun) {
    const std::string csv = accuracy::csvReport(sampleRuns());
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line.rfind("effect,format,input,input_type,width,height,passes,steps,max_abs,rmse,max_rel,lsb8,"
                         "psnr_db,non_finite,gpu_ms,wall_ms,reps,limit,meets_limit,beyond_share,worst_x,"
                         "worst_y,worst_channel,"
                         "worst_gpu,worst_ref",
                         0),
              0u)
        << line;
    int rows = 0;
    while (std::getline(in, line)) {
        ++rows;
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), 24) << line;
    }
    EXPECT_EQ(rows, 6);
    EXPECT_NE(csv.find("Blur,R8G8B8,b,uint8 srgb,4,3,1,1,0.003,0.0015,0.003,1.5,"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",8-bit LSB <= 1,no,"), std::string::npos);
}

TEST(AccuracyReportTest, MarkdownBlockReplacesOnlyTheGeneratedPart) {
    accuracy::ReportContext ctx;
    ctx.renderer = "test renderer";
    ctx.maxErrors = {1e-3};
    const std::string block = accuracy::markdownBlock(accuracy::summarize(sampleRuns()), ctx);
    EXPECT_EQ(block.rfind(accuracy::kBeginMarker, 0), 0u);
    EXPECT_NE(block.find("| Blur | R16G16B16A16F (3 ms) |"), std::string::npos) << block;
    EXPECT_NE(block.find("| Blur | R32G32B32A32F | 2e-05 rel | max rel <= 1e-5 | b | 0 % |"),
              std::string::npos)
        << block;

    const std::string doc = std::string("# Title\n\nprose before\n\n") + accuracy::kBeginMarker +
                            "\nold numbers\n" + accuracy::kEndMarker + "\n\nprose after\n";
    std::string out;
    std::string problem;
    ASSERT_TRUE(accuracy::replaceGeneratedBlock(doc, block, out, problem)) << problem;
    EXPECT_EQ(out.rfind("# Title\n\nprose before\n\n", 0), 0u);
    EXPECT_EQ(out.find("old numbers"), std::string::npos);
    EXPECT_NE(out.find("\nprose after\n"), std::string::npos);
    // Replacing again gives the same document.
    std::string again;
    ASSERT_TRUE(accuracy::replaceGeneratedBlock(out, block, again, problem));
    EXPECT_EQ(again, out);
    // No markers: the block is appended; broken markers are refused.
    ASSERT_TRUE(accuracy::replaceGeneratedBlock("# Only prose\n", block, out, problem));
    EXPECT_EQ(out, "# Only prose\n\n" + block);
    EXPECT_FALSE(accuracy::replaceGeneratedBlock(std::string("x\n") + accuracy::kBeginMarker + "\n", block,
                                                 out, problem));
    EXPECT_FALSE(accuracy::replaceGeneratedBlock(
        std::string(accuracy::kEndMarker) + "\n" + accuracy::kBeginMarker, block, out, problem));
}

TEST(AccuracyReportTest, DecadeLabels) {
    EXPECT_EQ(accuracy::decadeLabel(0), "1");
    EXPECT_EQ(accuracy::decadeLabel(2), "100");
    EXPECT_EQ(accuracy::decadeLabel(-1), "0.1");
    EXPECT_EQ(accuracy::decadeLabel(-2), "0.01");
    EXPECT_EQ(accuracy::decadeLabel(-5), "1e-5");
}

TEST(AccuracyReportTest, CanvasTextAndMarkers) {
    accuracy::Canvas c(40, 20, {255, 255, 255});
    c.text(1, 1, "1", {0, 0, 0});
    // The '1' glyph: its stem is column 2 (x = 3), rows 0-6.
    EXPECT_EQ(c.pixel(3, 1), (accuracy::Colour{0, 0, 0}));
    EXPECT_EQ(c.pixel(3, 7), (accuracy::Colour{0, 0, 0}));
    EXPECT_EQ(c.pixel(1, 1), (accuracy::Colour{255, 255, 255}));
    EXPECT_EQ(accuracy::Canvas::textWidth("ab"), 11);
    c.marker(30, 10, 4, accuracy::Marker::Square, {200, 0, 0});
    EXPECT_EQ(c.pixel(30, 10), (accuracy::Colour{200, 0, 0}));
    EXPECT_EQ(c.pixel(30, 1), (accuracy::Colour{255, 255, 255}));
}

TEST(AccuracyReportTest, PlotDrawsEveryPointInItsFormatsColour) {
    const auto s = accuracy::summarize(sampleRuns());
    accuracy::PlotOptions o;
    o.title = "test";
    const image::Image img = accuracy::renderWorkPrecisionPlot(s, o);
    ASSERT_EQ(img.width, o.width);
    ASSERT_EQ(img.height, o.height);
    ASSERT_EQ(img.channels, 3);
    // The fp32 colour (20, 150, 70) appears: its point, its legend entry and its limit line.
    long green = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            if (img.sample(x, y, 0) * 255 < 25 && img.sample(x, y, 1) * 255 > 145 &&
                img.sample(x, y, 1) * 255 < 155) {
                ++green;
            }
        }
    }
    EXPECT_GT(green, 40);
}

} // namespace
