#include "base/Diagnostic.h"

namespace ppfx {

Diagnostic& Diagnostics::report(Severity severity, std::string_view code, SourceLocation location,
                                std::string message) {
    if (severity == Severity::Error) {
        ++errorCount_;
    } else if (severity == Severity::Warning) {
        ++warningCount_;
    }
    items_.push_back(Diagnostic{severity, std::string(code), std::move(location), std::move(message), {}});
    return items_.back();
}

void Diagnostics::append(const Diagnostics& other) {
    for (const Diagnostic& d : other.items_) {
        items_.push_back(d);
    }
    errorCount_ += other.errorCount_;
    warningCount_ += other.warningCount_;
}

bool Diagnostics::has(std::string_view code) const {
    for (const Diagnostic& d : items_) {
        if (d.code == code) {
            return true;
        }
    }
    return false;
}

const char* severityName(Severity s) {
    switch (s) {
    case Severity::Note:
        return "note";
    case Severity::Warning:
        return "warning";
    case Severity::Error:
        return "error";
    }
    return "error";
}

namespace {

void appendOne(std::string& out, const Diagnostic& d, const std::string& indent) {
    out += indent;
    if (!d.location.file.empty()) {
        out += d.location.file;
        if (d.location.line > 0) {
            out += ':' + std::to_string(d.location.line);
            if (d.location.column > 0) {
                out += ':' + std::to_string(d.location.column);
            }
        }
        out += ": ";
    }
    out += severityName(d.severity);
    if (!d.code.empty()) {
        out += '[' + d.code + ']';
    }
    out += ": ";
    out += d.message;
    out += '\n';
    for (const Diagnostic& n : d.notes) {
        appendOne(out, n, indent + "  ");
    }
}

} // namespace

std::string formatDiagnostic(const Diagnostic& d) {
    std::string out;
    appendOne(out, d, "");
    return out;
}

std::string formatDiagnostics(const Diagnostics& diags) {
    std::string out;
    for (const Diagnostic& d : diags.all()) {
        appendOne(out, d, "");
    }
    return out;
}

} // namespace ppfx
