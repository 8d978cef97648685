// The one reading of a --size WIDTHxHEIGHT option, shared by every program that takes one (ppfx explain,
// render and accuracy, ppfx-view): one rule, one message, PPR008, so that a size one command refuses every
// other refuses in the same words, and the caller's exit code is the diagnostics' one (1, docs/cli.md).
#pragma once

#include "base/Diagnostic.h"

#include <optional>
#include <string>
#include <string_view>

namespace ppfx::cli {

struct ImageSize {
    int width = 0;
    int height = 0;
};

// WIDTHxHEIGHT (or WIDTHXHEIGHT): two whole numbers from 1 to INT_MAX in decimal digits, nothing around them.
// Whether the GPU can take the size is another question, answered later (PPR006).
std::optional<ImageSize> parseSize(std::string_view text);

// parseSize, with PPR008 at "--size" when the text is not a size.
std::optional<ImageSize> readSizeOption(const std::string& text, Diagnostics& diags);

} // namespace ppfx::cli
