// Saving a tuned value back where it came from: the parameter element of the .mat, or the override element
// in the .pp, that last set it (ParamValue::origin). Only that element's text changes; the rest of the file
// (comments, layout) stays byte for byte. The file is replaced atomically; the viewer's watcher then reloads
// it like any other edit.
#pragma once

#include "base/Diagnostic.h"
#include "runtime/ParameterBlock.h"

#include <string>

namespace ppfx::viewer {

// Reports PPR012 when the origin is not a file element that can be rewritten (a --set, a generated value, a
// self-closing element, a file changed since it was read).
bool saveParameter(const std::string& name, const runtime::ParamValue& value, Diagnostics& diags);

// The values as the file should spell them: the shortest text that reads back as the same float.
std::string formatValues(const std::vector<double>& values, bool integer);

} // namespace ppfx::viewer
