#include "accuracy/ReportWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace ppfx::accuracy {

namespace {

std::string typeOf(const image::Image& img) {
    return std::string(image::pixelTypeName(img.type)) +
           (img.encoding == image::Encoding::Srgb ? " srgb" : " linear") + ", " +
           std::to_string(img.channels) + " channels";
}

std::size_t countOf(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) {
        ++n;
    }
    return n;
}

} // namespace

std::string formatNumber(double v, int digits) {
    if (std::isnan(v)) {
        return "nan";
    }
    if (std::isinf(v)) {
        return v > 0 ? "inf" : "-inf";
    }
    if (v == 0.0) {
        return "0";
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

const std::vector<std::string>& csvColumns() {
    static const std::vector<std::string> c = {
        "effect",  "format",        "input",     "input_type", "width",       "height",       "passes",
        "steps",   "max_abs",       "rmse",      "max_rel",    "lsb8",        "psnr_db",      "non_finite",
        "gpu_ms",  "wall_ms",       "reps",      "limit",      "meets_limit", "beyond_share", "worst_x",
        "worst_y", "worst_channel", "worst_gpu", "worst_ref"};
    return c;
}

std::string csvReport(const std::vector<RunRecord>& records) {
    std::string out;
    for (std::size_t i = 0; i < csvColumns().size(); ++i) {
        out += (i == 0 ? "" : ",") + csvColumns()[i];
    }
    out += "\n";
    for (const RunRecord& r : records) {
        const ErrorMetrics& e = r.error;
        out +=
            r.effect + "," + format::textureFormatName(r.format) + "," + r.input + "," + r.inputType + "," +
            std::to_string(r.width) + "," + std::to_string(r.height) + "," + std::to_string(r.passes) + "," +
            std::to_string(r.steps) + "," + formatNumber(e.maxAbs, 6) + "," + formatNumber(e.rmse, 6) + "," +
            formatNumber(e.maxRel, 6) + "," + formatNumber(e.lsb8, 6) + "," + formatNumber(e.psnr, 6) + "," +
            std::to_string(e.nonFinite) + "," + formatNumber(r.gpuMs, 6) + "," + formatNumber(r.wallMs, 6) +
            "," + std::to_string(r.reps) + "," + limitText(r.format) + "," +
            (meetsLimit(r.format, e) ? "yes" : "no") + "," +
            formatNumber(e.samples > 0 ? static_cast<double>(e.beyond) / static_cast<double>(e.samples) : 0.0,
                         6) +
            "," + std::to_string(e.worstX) + "," + std::to_string(e.worstY) + "," +
            std::to_string(e.worstChannel) + "," + formatNumber(e.worstGpu, 9) + "," +
            formatNumber(e.worstRef, 9) + "\n";
    }
    return out;
}

std::string markdownBlock(const std::vector<EffectFormatSummary>& summaries, const ReportContext& ctx) {
    std::string md = std::string(kBeginMarker) + "\n\n";
    md += "Measured by `ppfx accuracy` on " + ctx.renderer + " (" + std::to_string(ctx.cpuThreads) +
          " CPU threads): " + std::to_string(ctx.width) + "x" + std::to_string(ctx.height) +
          " inputs, clock time " + formatNumber(ctx.settings.time.time) + " s, median of " +
          std::to_string(ctx.settings.reps) + " frames after " + std::to_string(ctx.settings.warmup) +
          " warm-up frames; the whole report took " + formatNumber(ctx.seconds, 3) + " s.\n\n";
    md += "Inputs:";
    for (std::size_t i = 0; i < ctx.inputs.size(); ++i) {
        const AccuracyInput& in = ctx.inputs[i];
        md += std::string(i == 0 ? " " : "; ") + "`" + in.name + "` (" + in.origin + ", " + typeOf(in.image) +
              ")";
    }
    md += ".\n\n";

    // Worst per format.
    md += "#### Worst per format\n\n";
    md += "| format | limit | within the limit | worst max rel (effect, input) | worst 8-bit LSB (effect, "
          "input) | "
          "median time (ms) |\n|---|---|---|---|---|---|\n";
    for (format::TextureFormat f :
         {format::TextureFormat::R8G8B8, format::TextureFormat::R8G8B8A8,
          format::TextureFormat::R16G16B16A16F, format::TextureFormat::R32G32B32A32F}) {
        const EffectFormatSummary* worstRel = nullptr;
        const EffectFormatSummary* worstLsb = nullptr;
        int within = 0;
        int total = 0;
        std::vector<double> times;
        for (const EffectFormatSummary& s : summaries) {
            if (s.format != f) {
                continue;
            }
            ++total;
            within += s.meetsLimit ? 1 : 0;
            times.push_back(s.wallMs);
            if (worstRel == nullptr || !(s.worst.maxRel <= worstRel->worst.maxRel)) {
                worstRel = &s;
            }
            if (worstLsb == nullptr || !(s.worst.lsb8 <= worstLsb->worst.lsb8)) {
                worstLsb = &s;
            }
        }
        if (total == 0) {
            continue;
        }
        std::sort(times.begin(), times.end());
        const double medianTime = times.size() % 2 == 1
                                      ? times[times.size() / 2]
                                      : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
        md += std::string("| ") + format::textureFormatName(f) + " | " + limitText(f) + " | " +
              std::to_string(within) + " of " + std::to_string(total) + " | " +
              formatNumber(worstRel->worst.maxRel) + " (" + worstRel->effect + ", " + worstRel->worstInput +
              ") | " + formatNumber(worstLsb->worst.lsb8) + " (" + worstLsb->effect + ", " +
              worstLsb->worstLsbInput + ") | " + formatNumber(medianTime) + " |\n";
    }

    // Beyond the limits.
    md += "\n#### Beyond the limits\n\n";
    std::string misses;
    for (const EffectFormatSummary& s : summaries) {
        if (s.meetsLimit) {
            continue;
        }
        const bool eightBit = !format::isFloatFormat(s.format);
        const double share = s.worst.samples > 0
                                 ? static_cast<double>(s.worst.beyond) / static_cast<double>(s.worst.samples)
                                 : 0.0;
        const char* channel = s.worst.worstChannel >= 0 ? &"RGBA"[s.worst.worstChannel] : "?";
        misses += "| " + s.effect + " | " + format::textureFormatName(s.format) + " | " +
                  (eightBit ? formatNumber(s.worst.lsb8) + " LSB" : formatNumber(s.worst.maxRel) + " rel") +
                  " | " + limitText(s.format) + " | " + (eightBit ? s.worstLsbInput : s.worstInput) + " | " +
                  formatNumber(100.0 * share, 2) + " % | " + s.worstInput + " " +
                  std::to_string(s.worst.worstX) + "," + std::to_string(s.worst.worstY) + " " +
                  std::string(channel, 1) + ": " + formatNumber(s.worst.worstGpu, 6) + " vs " +
                  formatNumber(s.worst.worstRef, 6) + " |\n";
    }
    if (misses.empty()) {
        md += "Every effect meets its format's limit on every input.\n";
    } else {
        md += "Samples beyond: the share of all compared samples (every input) whose working-space error "
              "exceeds "
              "the format's relative limit (1/255 for 8-bit formats). Worst sample: the largest relative "
              "error, "
              "its input, pixel (from the top-left) and channel, GPU against reference.\n\n"
              "| effect | format | measured | limit | worst input | samples beyond | worst sample |\n"
              "|---|---|---|---|---|---|---|\n" +
              misses;
    }

    // Cheapest format per maximum error.
    std::vector<std::string> effects;
    for (const EffectFormatSummary& s : summaries) {
        if (std::find(effects.begin(), effects.end(), s.effect) == effects.end()) {
            effects.push_back(s.effect);
        }
    }
    if (!ctx.maxErrors.empty()) {
        md += "\n#### Cheapest format meeting a maximum error\n\nThe format of lowest median time whose "
              "worst max "
              "relative error (over every input) is at most E; `none` when no format is.\n\n| effect |";
        std::string rule = "|---|";
        for (double e : ctx.maxErrors) {
            md += " E = " + formatNumber(e) + " |";
            rule += "---|";
        }
        md += "\n" + rule + "\n";
        for (const std::string& effect : effects) {
            md += "| " + effect + " |";
            for (double e : ctx.maxErrors) {
                const std::optional<EffectFormatSummary> best = cheapestFormat(summaries, effect, e);
                md += best ? std::string(" ") + format::textureFormatName(best->format) + " (" +
                                 formatNumber(best->wallMs) + " ms) |"
                           : std::string(" none |");
            }
            md += "\n";
        }
    }

    // Every effect and format.
    md += "\n#### Every effect and format\n\nErrors are the worst over the inputs; times the median over the "
          "inputs of each run's median.\n\n";
    md += "| effect | format | max abs | RMSE | max rel | 8-bit LSB | PSNR (dB) | wall ms | GPU ms | worst "
          "input | "
          "limit |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const EffectFormatSummary& s : summaries) {
        const ErrorMetrics& e = s.worst;
        md += "| " + s.effect + " | " + format::textureFormatName(s.format) + " | " + formatNumber(e.maxAbs) +
              " | " + formatNumber(e.rmse) + " | " + formatNumber(e.maxRel) + " | " + formatNumber(e.lsb8) +
              " | " + formatNumber(e.psnr, 4) + " | " + formatNumber(s.wallMs) + " | " +
              formatNumber(s.gpuMs) + " | " + s.worstInput + " | " + (s.meetsLimit ? "met" : "**missed**") +
              " |\n";
    }
    md += "\n" + std::string(kEndMarker) + "\n";
    return md;
}

bool replaceGeneratedBlock(const std::string& document, const std::string& block, std::string& out,
                           std::string& problem) {
    const std::size_t begins = countOf(document, kBeginMarker);
    const std::size_t ends = countOf(document, kEndMarker);
    if (begins == 0 && ends == 0) {
        out = document;
        if (!out.empty() && out.back() != '\n') {
            out += '\n';
        }
        out += (out.empty() ? "" : "\n") + block;
        return true;
    }
    if (begins != 1 || ends != 1) {
        problem = "the file must hold the generated block's BEGIN and END markers once each (found " +
                  std::to_string(begins) + " and " + std::to_string(ends) + ")";
        return false;
    }
    const std::size_t b = document.find(kBeginMarker);
    const std::size_t e = document.find(kEndMarker);
    if (e < b) {
        problem = "the generated block's END marker comes before its BEGIN marker";
        return false;
    }
    std::size_t after = e + std::string(kEndMarker).size();
    if (after < document.size() && document[after] == '\n') {
        ++after;
    }
    out = document.substr(0, b) + block + document.substr(after);
    return true;
}

} // namespace ppfx::accuracy
