#include "cli/FramePattern.h"

namespace ppfx::cli {

std::optional<FramePattern> FramePattern::parse(const std::string& pattern, std::string& error) {
    FramePattern p;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        std::string& text = p.perFrame_ ? p.after_ : p.before_;
        if (pattern[i] != '%') {
            text += pattern[i];
            continue;
        }
        const std::size_t start = i++;
        if (i < pattern.size() && pattern[i] == '%') {
            text += '%';
            continue;
        }
        bool zeroPad = false;
        if (i < pattern.size() && pattern[i] == '0') {
            zeroPad = true;
            ++i;
        }
        int width = 0;
        if (i < pattern.size() && pattern[i] >= '1' && pattern[i] <= '9') {
            width = pattern[i] - '0';
            ++i;
        }
        if (i >= pattern.size() || pattern[i] != 'd') {
            const std::string bad = pattern.substr(start, i + 1 - start);
            error = "'" + bad +
                    "' is not a frame number: write one %d (e.g. frame-%04d.png) for a file per frame, "
                    "%% for a percent sign";
            return std::nullopt;
        }
        if (p.perFrame_) {
            error = "more than one %d: a frame pattern holds one frame number";
            return std::nullopt;
        }
        p.perFrame_ = true;
        p.zeroPad_ = zeroPad;
        p.width_ = width;
    }
    return p;
}

std::string FramePattern::path(int frame) const {
    if (!perFrame_) {
        return before_;
    }
    std::string number = std::to_string(frame);
    if (number.size() < static_cast<std::size_t>(width_)) {
        number.insert(0, static_cast<std::size_t>(width_) - number.size(), zeroPad_ ? '0' : ' ');
    }
    return before_ + number + after_;
}

} // namespace ppfx::cli
