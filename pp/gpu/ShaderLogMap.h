// A driver's compile log as diagnostics at the original files: text only, no GL, so the mapping is tested
// with every log form gpu/DriverLogLine.h reads, without a driver.
#pragma once

#include "base/Diagnostic.h"
#include "shader/ShaderSource.h"

#include <string>
#include <string_view>

namespace ppfx::gpu {

// Turns a driver info log into diagnostics at the original file and line. Understands Mesa ("0:12(5): error:
// ...") and NVIDIA ("0(12) : error C0000: ...") styles, by the reported line through ShaderSource::lines;
// lines it cannot place go to the shader's main file.
void mapShaderLog(const std::string& log, const shader::ShaderSource& source, std::string_view code,
                  Severity defaultSeverity, Diagnostics& diags);

} // namespace ppfx::gpu
