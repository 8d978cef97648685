#include "base/SourceText.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ppfx {

SourceText::SourceText(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {
    lineStarts_.push_back(0);
    for (std::size_t i = 0; i < text_.size(); ++i) {
        if (text_[i] == '\n') {
            lineStarts_.push_back(i + 1);
        }
    }
}

std::optional<SourceText> SourceText::load(const std::string& path, Diagnostics& diags, std::string_view code,
                                           const SourceLocation& requestedFrom) {
    SourceLocation where = requestedFrom.file.empty() ? SourceLocation{path, 0, 0} : requestedFrom;
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(path, ec);
    if (std::filesystem::is_directory(st)) {
        diags.error(code, where, "'" + path + "' is a folder, not a file");
        return std::nullopt;
    }
    // A named pipe or a device would block the read (a FIFO nobody writes to, forever) or never end.
    if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
        diags.error(code, where, "'" + path + "' is not a regular file (a pipe, socket or device)");
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const bool exists = std::filesystem::exists(path, ec);
        diags.error(code, where,
                    exists ? "cannot read '" + path + "': " + std::strerror(errno)
                           : "file not found: '" + path + "'");
        return std::nullopt;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) {
        diags.error(code, where, "error while reading '" + path + "'");
        return std::nullopt;
    }
    return SourceText(path, buffer.str());
}

SourceLocation SourceText::locate(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
    const std::size_t line = static_cast<std::size_t>(it - lineStarts_.begin()); // 1-based
    const std::size_t column = offset - lineStarts_[line - 1] + 1;
    return SourceLocation{path_, static_cast<int>(line), static_cast<int>(column)};
}

} // namespace ppfx
