#include "image/NonFinite.h"

#include <cmath>

namespace ppfx::image {

std::optional<NonFinitePolicy> nonFinitePolicyFromName(const std::string& name) {
    if (name == "keep") {
        return NonFinitePolicy::Keep;
    }
    if (name == "zero") {
        return NonFinitePolicy::Zero;
    }
    if (name == "error") {
        return NonFinitePolicy::Error;
    }
    return std::nullopt;
}

NonFiniteScan scanNonFinite(const Image& img) {
    NonFiniteScan s;
    if (img.type != PixelType::F16 && img.type != PixelType::F32) {
        return s;
    }
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            bool bad = false;
            for (int c = 0; c < img.channels; ++c) {
                bad = bad || !std::isfinite(img.sample(x, y, c));
            }
            if (bad) {
                if (s.pixels == 0) {
                    s.firstX = x;
                    s.firstY = y;
                }
                ++s.pixels;
            }
        }
    }
    return s;
}

bool applyNonFinitePolicy(Image& img, NonFinitePolicy policy, const std::string& path, Diagnostics& diags) {
    const NonFiniteScan s = scanNonFinite(img);
    if (s.pixels == 0) {
        return true;
    }
    const std::string what = std::to_string(s.pixels) + " pixel(s) with NaN or Inf, the first at " +
                             std::to_string(s.firstX) + "," + std::to_string(s.firstY) +
                             " (from the top-left)";
    const SourceLocation where{path, 0, 0};
    switch (policy) {
    case NonFinitePolicy::Error:
        diags.error("PPI011", where, what + "; refused (--non-finite error)");
        return false;
    case NonFinitePolicy::Zero:
        for (int y = 0; y < img.height; ++y) {
            for (int x = 0; x < img.width; ++x) {
                for (int c = 0; c < img.channels; ++c) {
                    if (!std::isfinite(img.sample(x, y, c))) {
                        img.store(x, y, c, 0.0f);
                    }
                }
            }
        }
        diags.warning("PPI010", where, what + "; set to 0 (--non-finite zero)");
        return true;
    case NonFinitePolicy::Keep:
        diags.warning("PPI010", where,
                      what + "; passed to the chain as they are (--non-finite zero or error to change)");
        return true;
    }
    return true;
}

} // namespace ppfx::image
