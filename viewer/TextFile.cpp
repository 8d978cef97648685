#include "viewer/TextFile.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ppfx::viewer {

namespace fs = std::filesystem;

std::optional<TextFile> TextFile::read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in || !fs::is_regular_file(path)) {
        return std::nullopt;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    TextFile f;
    f.path_ = path;
    f.text_ = ss.str();
    return f;
}

std::size_t TextFile::offsetOf(int line, int column) const {
    if (line <= 0 || column <= 0) {
        return std::string::npos;
    }
    std::size_t offset = 0;
    for (int l = 1; l < line; ++l) {
        offset = text_.find('\n', offset);
        if (offset == std::string::npos) {
            return std::string::npos;
        }
        ++offset;
    }
    offset += static_cast<std::size_t>(column - 1);
    return offset < text_.size() ? offset : std::string::npos;
}

std::string TextFile::indentAt(std::size_t offset) const {
    const std::size_t start = offset == 0 ? 0 : text_.rfind('\n', offset - 1) + 1; // npos + 1 == 0
    const std::string before = text_.substr(start, offset - start);
    return before.find_first_not_of(" \t") == std::string::npos ? before : std::string();
}

std::string TextFile::newline() const {
    const std::size_t nl = text_.find('\n');
    return nl != std::string::npos && nl > 0 && text_[nl - 1] == '\r' ? "\r\n" : "\n";
}

bool TextFile::replace(std::string& problem) const {
    const fs::path tmp = fs::path(path_).concat(".ppfx-save");
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text_;
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            problem = "the file cannot be written";
            return false;
        }
    }
    std::error_code ec;
    fs::rename(tmp, path_, ec);
    if (ec) {
        fs::remove(tmp, ec);
        problem = "the file cannot be replaced: " + ec.message();
        return false;
    }
    return true;
}

} // namespace ppfx::viewer
