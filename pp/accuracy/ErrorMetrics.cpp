#include "accuracy/ErrorMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfx::accuracy {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool sameNonFinite(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || (std::isinf(a) && a == b);
}

} // namespace

double psnrFromMse(double mse, double peak) {
    if (!(mse > 0.0)) {
        return mse == 0.0 ? kInf : -kInf;
    }
    return 10.0 * std::log10(peak * peak / mse);
}

ErrorMetrics workingError(const reference::RefImage& gpu, const reference::RefImage& ref, int channels,
                          double relThreshold) {
    ErrorMetrics m;
    if (gpu.width != ref.width || gpu.height != ref.height || gpu.pixels.size() != ref.pixels.size()) {
        m.maxAbs = m.rmse = m.maxRel = kInf;
        m.psnr = -kInf;
        m.nonFinite = 1;
        return m;
    }
    const int n = std::clamp(channels, 1, 4);
    double sumSq = 0.0;
    for (std::size_t i = 0; i < gpu.pixels.size(); ++i) {
        for (int k = 0; k < n; ++k) {
            const double g = gpu.pixels[i][k];
            const double r = ref.pixels[i][k];
            ++m.samples;
            if (!std::isfinite(g) || !std::isfinite(r)) {
                if (!sameNonFinite(g, r)) {
                    ++m.nonFinite;
                    ++m.beyond;
                }
                continue;
            }
            const double d = std::fabs(g - r);
            const double rel = d / std::max(1.0, std::fabs(r));
            m.maxAbs = std::max(m.maxAbs, d);
            if (rel > m.maxRel || m.worstChannel < 0) {
                m.maxRel = rel;
                m.worstX = static_cast<int>(i % static_cast<std::size_t>(gpu.width));
                m.worstY = gpu.height - 1 - static_cast<int>(i / static_cast<std::size_t>(gpu.width));
                m.worstChannel = k;
                m.worstGpu = g;
                m.worstRef = r;
            }
            if (relThreshold > 0.0 && rel > relThreshold) {
                ++m.beyond;
            }
            sumSq += d * d;
        }
    }
    if (m.nonFinite > 0) {
        m.maxAbs = m.rmse = m.maxRel = kInf;
        m.psnr = -kInf;
        return m;
    }
    const double mse = m.samples > 0 ? sumSq / static_cast<double>(m.samples) : 0.0;
    m.rmse = std::sqrt(mse);
    m.psnr = psnrFromMse(mse);
    return m;
}

double lsbError8(const reference::RefImage& gpu8, const reference::RefImage& ref, int channels) {
    if (gpu8.width != ref.width || gpu8.height != ref.height || gpu8.pixels.size() != ref.pixels.size()) {
        return kInf;
    }
    const int n = std::clamp(channels, 1, 4);
    double worst = 0.0;
    for (std::size_t i = 0; i < gpu8.pixels.size(); ++i) {
        for (int k = 0; k < n; ++k) {
            const double r = ref.pixels[i][k];
            const double g = gpu8.pixels[i][k];
            if (std::isnan(r) || std::isnan(g)) {
                if (!(std::isnan(r) && std::isnan(g))) {
                    return kInf;
                }
                continue;
            }
            const double expected = std::clamp(r, 0.0, 1.0) * 255.0;
            worst = std::max(worst, std::fabs(g * 255.0 - expected));
        }
    }
    return worst;
}

double median(std::vector<double> v) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace ppfx::accuracy
