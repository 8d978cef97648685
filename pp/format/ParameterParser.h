// Typed parameter elements (<Float Name="...">1 2</Float>, <Texture .../>), shared by .mat files and by
// parameter overrides inside a .pp Pass.
#pragma once

#include "format/MaterialDef.h"
#include "format/SearchPaths.h"
#include "format/XmlDocument.h"

#include <optional>

namespace ppfx::format {

// Parses one parameter element. Reports PPM003..PPM010, PPM013, PPM015, PPM016, PPM019 and returns nothing on
// error. Texture files are resolved against baseDir, then paths.textureRoots.
std::optional<ParameterDef> parseParameter(const XmlDocument& doc, pugi::xml_node element,
                                           const std::string& baseDir, const SearchPaths& paths,
                                           Diagnostics& diags);

// Parses a parameter value given as text (for --set overrides): numbers separated by spaces or commas.
// Returns false with a message when the count or the numbers are wrong.
bool parseValues(std::string_view text, ParamType type, std::vector<double>& out, std::string& problem);

// Splits "PixelKernel[3]" into ("PixelKernel", 3); a plain name gives index -1. False on malformed brackets.
bool splitArrayName(std::string_view name, std::string& base, int& index);

// Rules every parameter obeys whatever its origin (.mat, .pp override, --set): reserved names have fixed
// types, scales are finite and in (0, 1e4]. Reports PPM015/PPM016 at where; returns false on error.
bool checkReservedParameter(const ParameterDef& p, Diagnostics& diags);

} // namespace ppfx::format
