#include "viewer/ParameterSaver.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ppfx::viewer {

namespace fs = std::filesystem;

std::string formatValues(const std::vector<double>& values, bool integer) {
    std::string out;
    for (double v : values) {
        char buf[48];
        if (integer) {
            std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(std::llround(v)));
        } else {
            // The fewest digits that give the same float back (the value the GPU sees).
            for (int digits = 6; digits <= 9; ++digits) {
                std::snprintf(buf, sizeof buf, "%.*g", digits, v);
                if (static_cast<float>(std::strtod(buf, nullptr)) == static_cast<float>(v)) {
                    break;
                }
            }
        }
        if (!out.empty()) {
            out += ' ';
        }
        out += buf;
    }
    return out;
}

bool saveParameter(const std::string& name, const runtime::ParamValue& value, Diagnostics& diags) {
    const SourceLocation& at = value.origin;
    auto refuse = [&](const std::string& why) {
        diags.error("PPR012", at.file.empty() ? SourceLocation{name, 0, 0} : at,
                    "cannot save '" + name + "': " + why);
        return false;
    };
    if (at.file.empty() || at.line <= 0 || !fs::is_regular_file(at.file)) {
        return refuse("it was not set by a file element (a --set or a runtime value)");
    }
    std::ifstream in(at.file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    // Line and column (1-based, bytes) of the element's '<'.
    std::size_t offset = 0;
    for (int line = 1; line < at.line; ++line) {
        offset = text.find('\n', offset);
        if (offset == std::string::npos) {
            return refuse("the file changed since it was read");
        }
        ++offset;
    }
    offset += static_cast<std::size_t>(at.column - 1);
    if (offset >= text.size() || text[offset] != '<') {
        return refuse("the file changed since it was read");
    }
    const std::size_t close = text.find('>', offset);
    if (close == std::string::npos || text[close - 1] == '/') {
        return refuse("the element has no text to replace");
    }
    const std::size_t end = text.find('<', close);
    if (end == std::string::npos || text.compare(end, 2, "</") != 0) {
        return refuse("the element's value is not plain text");
    }
    text.replace(close + 1, end - close - 1, formatValues(value.values, format::isIntegerType(value.type)));
    const fs::path tmp = fs::path(at.file).concat(".ppfx-save");
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            return refuse("the file cannot be written");
        }
    }
    std::error_code ec;
    fs::rename(tmp, at.file, ec);
    if (ec) {
        fs::remove(tmp, ec);
        return refuse("the file cannot be replaced: " + ec.message());
    }
    return true;
}

} // namespace ppfx::viewer
