// Non-finite pixels (NaN, +-Inf) in float images: found, counted and reported before any GPU work, then kept,
// zeroed or refused as the user asks (`ppfx apply --non-finite`). Integer images cannot hold them.
#pragma once

#include "base/Diagnostic.h"
#include "image/Image.h"

#include <cstdint>
#include <optional>
#include <string>

namespace ppfx::image {

enum class NonFinitePolicy {
    Keep,  // pass them to the chain as they are (the default: what the GPU does with them is the effect's)
    Zero,  // replace every non-finite channel by 0
    Error, // refuse the image
};

std::optional<NonFinitePolicy> nonFinitePolicyFromName(const std::string& name); // keep, zero, error

struct NonFiniteScan {
    std::uint64_t pixels = 0; // pixels with at least one non-finite channel
    int firstX = -1;          // the first such pixel in reading order (top-left origin)
    int firstY = -1;
};

NonFiniteScan scanNonFinite(const Image& img);

// Scans img and applies the policy: reports PPI010 (warning: count and first position) for Keep and Zero,
// PPI011 (error) for Error, and zeroes the channels for Zero. Returns false when the image is refused.
bool applyNonFinitePolicy(Image& img, NonFinitePolicy policy, const std::string& path, Diagnostics& diags);

} // namespace ppfx::image
