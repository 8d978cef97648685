#include "accuracy/AccuracySummary.h"

#include "accuracy/ErrorMetrics.h"

#include <algorithm>
#include <cmath>

namespace ppfx::accuracy {

namespace {

// NaN-safe "a is worse than b" for error measures (NaN counts as the worst).
bool worse(double a, double b) {
    return std::isnan(a) ? !std::isnan(b) : a > b;
}

} // namespace

std::string limitText(format::TextureFormat f) {
    switch (f) {
    case format::TextureFormat::R8G8B8:
    case format::TextureFormat::R8G8B8A8:
        return "8-bit LSB <= 1";
    case format::TextureFormat::R16G16B16A16F:
        return "max rel <= 1e-3";
    case format::TextureFormat::R32G32B32A32F:
        return "max rel <= 1e-5";
    }
    return {};
}

double limitMeasure(format::TextureFormat f, const ErrorMetrics& e) {
    return format::isFloatFormat(f) ? e.maxRel : e.lsb8;
}

double relativeThreshold(format::TextureFormat f) {
    switch (f) {
    case format::TextureFormat::R8G8B8:
    case format::TextureFormat::R8G8B8A8:
        return 1.0 / 255.0;
    case format::TextureFormat::R16G16B16A16F:
        return 1e-3;
    case format::TextureFormat::R32G32B32A32F:
        return 1e-5;
    }
    return 0.0;
}

bool meetsLimit(format::TextureFormat f, const ErrorMetrics& e) {
    const double m = limitMeasure(f, e);
    switch (f) {
    case format::TextureFormat::R8G8B8:
    case format::TextureFormat::R8G8B8A8:
        return m <= 1.0;
    case format::TextureFormat::R16G16B16A16F:
        return m <= 1e-3;
    case format::TextureFormat::R32G32B32A32F:
        return m <= 1e-5;
    }
    return false;
}

std::vector<EffectFormatSummary> summarize(const std::vector<RunRecord>& records) {
    std::vector<EffectFormatSummary> out;
    std::vector<std::vector<double>> walls;
    std::vector<std::vector<double>> gpus;
    for (const RunRecord& r : records) {
        auto it = std::find_if(out.begin(), out.end(), [&](const EffectFormatSummary& s) {
            return s.effect == r.effect && s.format == r.format;
        });
        std::size_t i = static_cast<std::size_t>(it - out.begin());
        if (it == out.end()) {
            EffectFormatSummary s;
            s.effect = r.effect;
            s.format = r.format;
            s.worst = r.error;
            s.worstInput = r.input;
            s.worstLsbInput = r.input;
            out.push_back(s);
            walls.emplace_back();
            gpus.emplace_back();
        } else {
            EffectFormatSummary& s = *it;
            ErrorMetrics& w = s.worst;
            if (worse(r.error.maxRel, w.maxRel)) {
                s.worstInput = r.input;
                w.worstX = r.error.worstX;
                w.worstY = r.error.worstY;
                w.worstChannel = r.error.worstChannel;
                w.worstGpu = r.error.worstGpu;
                w.worstRef = r.error.worstRef;
            }
            if (worse(r.error.lsb8, w.lsb8)) {
                s.worstLsbInput = r.input;
            }
            w.maxAbs = worse(r.error.maxAbs, w.maxAbs) ? r.error.maxAbs : w.maxAbs;
            w.rmse = worse(r.error.rmse, w.rmse) ? r.error.rmse : w.rmse;
            w.maxRel = worse(r.error.maxRel, w.maxRel) ? r.error.maxRel : w.maxRel;
            w.lsb8 = worse(r.error.lsb8, w.lsb8) ? r.error.lsb8 : w.lsb8;
            w.psnr = std::min(w.psnr, r.error.psnr);
            w.nonFinite += r.error.nonFinite;
            w.samples += r.error.samples;
            w.beyond += r.error.beyond;
        }
        out[i].inputs += 1;
        walls[i].push_back(r.wallMs);
        gpus[i].push_back(r.gpuMs);
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i].wallMs = median(walls[i]);
        out[i].gpuMs = median(gpus[i]);
        out[i].meetsLimit = meetsLimit(out[i].format, out[i].worst);
    }
    return out;
}

std::optional<EffectFormatSummary> cheapestFormat(const std::vector<EffectFormatSummary>& summaries,
                                                  const std::string& effect, double maxError) {
    std::optional<EffectFormatSummary> best;
    for (const EffectFormatSummary& s : summaries) {
        if (s.effect != effect || !(s.worst.maxRel <= maxError)) {
            continue;
        }
        if (!best || s.wallMs < best->wallMs) {
            best = s;
        }
    }
    return best;
}

} // namespace ppfx::accuracy
