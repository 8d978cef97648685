#include "viewer/ParameterSaver.h"

#include "viewer/TextFile.h"

#include <cmath>
#include <cstdio>

namespace ppfx::viewer {

namespace {

bool refuse(Diagnostics& diags, const SourceLocation& at, const std::string& name, const std::string& why) {
    diags.error("PPR012", at.file.empty() ? SourceLocation{name, 0, 0} : at,
                "cannot save '" + name + "': " + why);
    return false;
}

bool write(const TextFile& file, Diagnostics& diags, const SourceLocation& at, const std::string& name) {
    std::string problem;
    return file.replace(problem) || refuse(diags, at, name, problem);
}

// The offset of the '>' that ends the start tag at `open`, skipping quoted attribute values.
std::size_t endOfStartTag(const std::string& text, std::size_t open) {
    char quote = 0;
    for (std::size_t i = open; i < text.size(); ++i) {
        if (quote != 0) {
            quote = text[i] == quote ? 0 : quote;
        } else if (text[i] == '"' || text[i] == '\'') {
            quote = text[i];
        } else if (text[i] == '>') {
            return i;
        }
    }
    return std::string::npos;
}

std::string elementText(const std::string& name, const runtime::ParamValue& value) {
    const std::string type = format::paramTypeName(value.type);
    return "<" + type + " Name=\"" + name + "\">" +
           formatValues(value.values, format::isIntegerType(value.type)) + "</" + type + ">";
}

} // namespace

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
    if (at.file.empty() || at.line <= 0) {
        return refuse(diags, at, name, "it was not set by a file element (a --set or a runtime value)");
    }
    std::optional<TextFile> file = TextFile::read(at.file);
    if (!file) {
        return refuse(diags, at, name, "it was not set by a file element (a --set or a runtime value)");
    }
    std::string& text = file->text();
    const std::size_t offset = file->offsetOf(at.line, at.column);
    if (offset == std::string::npos || text[offset] != '<') {
        return refuse(diags, at, name, "the file changed since it was read");
    }
    const std::size_t close = endOfStartTag(text, offset);
    if (close == std::string::npos || text[close - 1] == '/') {
        return refuse(diags, at, name, "the element has no text to replace");
    }
    const std::size_t end = text.find('<', close);
    if (end == std::string::npos || text.compare(end, 2, "</") != 0) {
        return refuse(diags, at, name, "the element's value is not plain text");
    }
    text.replace(close + 1, end - close - 1, formatValues(value.values, format::isIntegerType(value.type)));
    return write(*file, diags, at, name);
}

bool addParameterElement(const SourceLocation& parent, const std::string& element, const std::string& name,
                         const runtime::ParamValue& value, Diagnostics& diags) {
    std::optional<TextFile> file = TextFile::read(parent.file);
    const std::size_t open = file ? file->offsetOf(parent.line, parent.column) : std::string::npos;
    if (open == std::string::npos || file->text().compare(open, element.size() + 1, "<" + element) != 0) {
        return refuse(diags, parent, name, "the file changed since it was read");
    }
    std::string& text = file->text();
    const std::size_t gt = endOfStartTag(text, open);
    if (gt == std::string::npos) {
        return refuse(diags, parent, name, "the file changed since it was read");
    }
    const std::string nl = file->newline();
    const std::string indent = file->indentAt(open);
    const std::string step = indent.empty() ? std::string("  ") : indent; // a child of the root: one level
    const std::string child = elementText(name, value);
    if (text[gt - 1] == '/') {
        // <Controller Class="X" /> becomes <Controller Class="X">, the child, </Controller>.
        std::size_t slash = gt - 1;
        while (slash > open && (text[slash - 1] == ' ' || text[slash - 1] == '\t')) {
            --slash;
        }
        text.replace(slash, gt + 1 - slash,
                     ">" + nl + indent + step + child + nl + indent + "</" + element + ">");
        return write(*file, diags, parent, name);
    }
    const std::size_t close = text.find("</" + element, gt);
    if (close == std::string::npos) {
        return refuse(diags, parent, name, "the element's end was not found");
    }
    const std::size_t firstChild = text.find('<', gt + 1);
    const std::string childIndent = firstChild < close && !file->indentAt(firstChild).empty()
                                        ? file->indentAt(firstChild)
                                        : indent + step;
    const std::size_t lineStart = close - file->indentAt(close).size();
    if (lineStart > 0 && text[lineStart - 1] == '\n') {
        text.insert(lineStart, childIndent + child + nl); // the end tag has its own line
    } else {
        text.insert(close, nl + childIndent + child + nl + indent);
    }
    return write(*file, diags, parent, name);
}

} // namespace ppfx::viewer
