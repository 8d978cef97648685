// GoogleTest predicates over Diagnostics, shared by the parser, loader and shader tests.
#pragma once

#include "base/Diagnostic.h"

#include <gtest/gtest.h>
#include <string>
#include <string_view>

namespace ppfx::test {

// Success when diags holds a diagnostic with this code, severity and exact position.
inline ::testing::AssertionResult hasDiagAt(const Diagnostics& diags, std::string_view code, Severity sev,
                                            const std::string& file, int line, int column) {
    for (const Diagnostic& d : diags.all()) {
        if (d.code == code && d.severity == sev && d.location.file == file && d.location.line == line &&
            d.location.column == column) {
            return ::testing::AssertionSuccess();
        }
    }
    return ::testing::AssertionFailure() << "no " << severityName(sev) << "[" << code << "] at " << file << ":"
                                         << line << ":" << column << "; got:\n"
                                         << formatDiagnostics(diags);
}

inline std::size_t countCode(const Diagnostics& diags, std::string_view code) {
    std::size_t n = 0;
    for (const Diagnostic& d : diags.all()) {
        n += d.code == code ? 1 : 0;
    }
    return n;
}

} // namespace ppfx::test
