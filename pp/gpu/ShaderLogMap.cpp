#include "gpu/ShaderLogMap.h"

#include "gpu/DriverLogLine.h"

#include <sstream>

namespace ppfx::gpu {

void mapShaderLog(const std::string& log, const shader::ShaderSource& source, std::string_view code,
                  Severity defaultSeverity, Diagnostics& diags) {
    std::istringstream in(log);
    std::string line;
    Diagnostic* last = nullptr;
    const std::string mainFile = source.files.empty() ? std::string() : source.files.front();
    while (std::getline(in, line)) {
        if (line.empty()) {
            continue;
        }
        const std::optional<DriverLogLine> parsed = DriverLogLine::parse(line);
        if (!parsed) {
            if (last != nullptr) {
                last->notes.push_back(Diagnostic{Severity::Note, "", {}, line, {}});
            } else {
                last = &diags.report(defaultSeverity, code, {mainFile, 0, 0}, line);
            }
            continue;
        }
        // By the line alone (ShaderSource.h says why the source-string number is not trusted).
        const SourceLocation loc = source.locate(parsed->line, parsed->column);
        const Severity sev = parsed->error ? Severity::Error : Severity::Warning;
        const std::string& message = parsed->message;
        // A warning-level line in a failed compile stays a warning; the failure itself is an error below it.
        std::string_view c = sev == Severity::Error ? code : std::string_view("PPS005");
        last = &diags.report(sev, c, loc, message);
    }
}

} // namespace ppfx::gpu
