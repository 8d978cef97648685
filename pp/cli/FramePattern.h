// The file name `ppfx render -o` writes frames to: a name, or a name with one %d (frame-%04d.png) for a file
// per frame. Parsed here and never handed to printf, where a %s or %n in a user's file name would read or
// write memory that is not there.
#pragma once

#include <optional>
#include <string>

namespace ppfx::cli {

class FramePattern {
public:
    // Accepts at most one %d, with an optional 0 flag and a width up to 9 (%d, %4d, %04d), and %% for a
    // percent sign. Anything else after a % is refused: nullopt, with the reason in error.
    static std::optional<FramePattern> parse(const std::string& pattern, std::string& error);

    // Whether every frame gets its own file (the pattern holds a %d).
    [[nodiscard]] bool perFrame() const { return perFrame_; }
    // The file of frame number frame (>= 0).
    [[nodiscard]] std::string path(int frame) const;

private:
    std::string before_; // %% already turned into %
    std::string after_;
    int width_ = 0;
    bool zeroPad_ = false;
    bool perFrame_ = false;
};

} // namespace ppfx::cli
