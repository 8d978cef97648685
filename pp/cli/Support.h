// Pieces every subcommand uses: search paths from the options, the registries, printing diagnostics, a
// context.
#pragma once

#include "base/Diagnostic.h"
#include "cli/Commands.h"
#include "format/SearchPaths.h"
#include "gpu/EglContext.h"
#include "runtime/ChainLoader.h"
#include "runtime/Registries.h"

#include <memory>

namespace ppfx::cli {

// The search paths of the options; warns (PPR015) about a --data-dir or PPFX_DATA_DIR that is not a folder.
format::SearchPaths searchPaths(const CommonOptions& o, Diagnostics& diags);
runtime::Registries builtinRegistries();
// Prints diagnostics to stderr, gcc-style.
void printDiagnostics(const Diagnostics& d);
std::unique_ptr<gpu::EglContext> makeContext(const CommonOptions& o, Diagnostics& diags);
// Parses the --set values; malformed ones are reported as PPR007.
std::vector<runtime::ParamOverride> parseOverrides(const std::vector<std::string>& sets, Diagnostics& diags);

} // namespace ppfx::cli
