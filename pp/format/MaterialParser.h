// Parse stage of .mat files: text -> immutable MaterialDef, with every problem of the file reported at once.
#pragma once

#include "format/MaterialDef.h"
#include "format/SearchPaths.h"

#include <memory>
#include <optional>

namespace ppfx::format {

// Parses the material at path. `from` is where it was referenced (the Pass element), used when the file
// itself cannot be read. Returns nothing when any error was reported.
std::optional<MaterialDef> parseMaterialFile(const std::string& path, const SearchPaths& paths,
                                             Diagnostics& diags, const SourceLocation& from = {});
std::optional<MaterialDef> parseMaterialText(const std::string& path, const std::string& text,
                                             const SearchPaths& paths, Diagnostics& diags);

} // namespace ppfx::format
