// A text file read whole, edited in memory and replaced atomically (written beside it, then renamed over it),
// so a reader never sees half a file. What the savers of tuned values share.
#pragma once

#include <optional>
#include <string>

namespace ppfx::viewer {

class TextFile {
public:
    static std::optional<TextFile> read(const std::string& path);

    // The byte offset of a 1-based line and column (bytes); npos when the file has no such position.
    [[nodiscard]] std::size_t offsetOf(int line, int column) const;
    // The whitespace that starts the line holding this offset, when only whitespace precedes the offset.
    [[nodiscard]] std::string indentAt(std::size_t offset) const;
    // "\r\n" when the file's first line ends so, else "\n": inserted lines match the file.
    [[nodiscard]] std::string newline() const;
    [[nodiscard]] std::string& text() { return text_; }
    [[nodiscard]] const std::string& path() const { return path_; }
    // Writes the text over the file; false with the reason.
    bool replace(std::string& problem) const;

private:
    std::string path_;
    std::string text_;
};

} // namespace ppfx::viewer
