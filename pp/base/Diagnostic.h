// Diagnostics as data: every stage reports problems into a Diagnostics sink instead of throwing or printing,
// so a caller sees every problem of a file at once and can print them gcc-style, as JSON, or in an overlay.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ppfx {

enum class Severity { Note, Warning, Error };

// A position in a source file. line and column are 1-based; 0 means "unknown" (the file as a whole).
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
};

struct Diagnostic {
    Severity severity = Severity::Error;
    std::string code; // stable identifier, e.g. "PPC006"; listed in docs/formats.md
    SourceLocation location;
    std::string message;
    std::vector<Diagnostic> notes; // attached explanations ("first defined here")
};

// Collects diagnostics of one operation. Not thread-safe; give each worker its own.
class Diagnostics {
public:
    Diagnostic& report(Severity severity, std::string_view code, SourceLocation location,
                       std::string message);
    Diagnostic& error(std::string_view code, SourceLocation location, std::string message) {
        return report(Severity::Error, code, std::move(location), std::move(message));
    }
    Diagnostic& warning(std::string_view code, SourceLocation location, std::string message) {
        return report(Severity::Warning, code, std::move(location), std::move(message));
    }

    void append(const Diagnostics& other);

    [[nodiscard]] bool hasErrors() const { return errorCount_ > 0; }
    [[nodiscard]] std::size_t errorCount() const { return errorCount_; }
    [[nodiscard]] std::size_t warningCount() const { return warningCount_; }
    [[nodiscard]] const std::vector<Diagnostic>& all() const { return items_; }
    [[nodiscard]] bool empty() const { return items_.empty(); }
    // True when some diagnostic carries this code (tests use it).
    [[nodiscard]] bool has(std::string_view code) const;

private:
    std::vector<Diagnostic> items_;
    std::size_t errorCount_ = 0;
    std::size_t warningCount_ = 0;
};

// gcc-style rendering: "file:line:col: error[CODE]: message", notes indented below, so editors can jump to
// them.
std::string formatDiagnostic(const Diagnostic& d);
std::string formatDiagnostics(const Diagnostics& diags);

const char* severityName(Severity s);

} // namespace ppfx
