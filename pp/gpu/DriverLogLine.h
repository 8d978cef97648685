// One line of a GLSL compiler's info log, read as the drivers write them: Mesa "0:12(5): error: ..." (source
// string 0, line 12, column 5) and NVIDIA "0(12) : error C0000: ...". Text only, no GL: gpu/Program.h maps
// the parsed lines to the original files (mapShaderLog). Hand-written rather than a regular expression, whose
// std::regex recursion per character a long log line would pay in stack.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace ppfx::gpu {

struct DriverLogLine {
    int sourceString = 0; // read, not used for mapping: ShaderSource has no #line directives (see there)
    int line = 0;
    int column = 0;     // 0 when the driver gives none (NVIDIA)
    bool error = false; // else a warning (Mesa's "info" too)
    std::string message;

    // The line in one of the two styles, or nothing. A number too large for an int reads as the largest int.
    static std::optional<DriverLogLine> parse(std::string_view line);
};

} // namespace ppfx::gpu
