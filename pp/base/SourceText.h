// A file's text with an index of line starts, so a byte offset (what XML and GLSL tools report) becomes the
// line:column a person and an editor understand.
#pragma once

#include "base/Diagnostic.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx {

class SourceText {
public:
    SourceText() = default;
    SourceText(std::string path, std::string text);

    // Reads a whole file. On failure reports `code` (missing, unreadable, a folder) and returns nothing.
    static std::optional<SourceText> load(const std::string& path, Diagnostics& diags, std::string_view code,
                                          const SourceLocation& requestedFrom = {});

    [[nodiscard]] const std::string& path() const { return path_; }
    [[nodiscard]] const std::string& text() const { return text_; }
    // 1-based line and byte column of an offset into text(); offsets past the end map to the end.
    [[nodiscard]] SourceLocation locate(std::size_t offset) const;
    [[nodiscard]] int lineCount() const { return static_cast<int>(lineStarts_.size()); }

private:
    std::string path_;
    std::string text_;
    std::vector<std::size_t> lineStarts_;
};

} // namespace ppfx
