#include "cli/SizeOption.h"

#include <charconv>

namespace ppfx::cli {

namespace {

// A whole number of digits only: from_chars alone would take a sign, and sscanf leading blanks and a "+".
std::optional<int> positiveNumber(std::string_view digits) {
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos) {
        return std::nullopt;
    }
    int value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc() || end != digits.data() + digits.size() || value < 1) {
        return std::nullopt;
    }
    return value;
}

} // namespace

std::optional<ImageSize> parseSize(std::string_view text) {
    const std::size_t x = text.find_first_of("xX");
    if (x == std::string_view::npos) {
        return std::nullopt;
    }
    const std::optional<int> w = positiveNumber(text.substr(0, x));
    const std::optional<int> h = positiveNumber(text.substr(x + 1));
    if (!w || !h) {
        return std::nullopt;
    }
    return ImageSize{*w, *h};
}

std::optional<ImageSize> readSizeOption(const std::string& text, Diagnostics& diags) {
    std::optional<ImageSize> size = parseSize(text);
    if (!size) {
        diags.error("PPR008", SourceLocation{"--size", 0, 0},
                    "expected WIDTHxHEIGHT, two positive whole numbers such as 1920x1080, got '" + text +
                        "'");
    }
    return size;
}

} // namespace ppfx::cli
