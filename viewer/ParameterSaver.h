// Saving a tuned value back where it came from: the parameter element of the .mat, or the override element
// in the .pp, that last set it (ParamValue::origin), or a class attribute's element inside <Controller>
// (ControllerSaver.h decides which attribute). Only that element's text changes, or one element is added; the
// rest of the file (comments, layout) stays byte for byte. The file is replaced atomically; the viewer's
// watcher then reloads it like any other edit.
#pragma once

#include "base/Diagnostic.h"
#include "runtime/ParameterBlock.h"

#include <string>

namespace ppfx::viewer {

// Writes value.values as the text of the element at value.origin. Reports PPR012 when the origin is not a
// file element that can be rewritten (a --set, a generated value, a self-closing element, a file changed
// since it was read).
bool saveParameter(const std::string& name, const runtime::ParamValue& value, Diagnostics& diags);

// Adds `<TYPE Name="NAME">VALUES</TYPE>` as the last child of the element `<ELEMENT ...>` at `parent` (a
// self-closing one is opened and closed), on its own line, indented as the element's other children, else
// one step (the element's own indentation) deeper than the element. PPR012 when the file changed.
bool addParameterElement(const SourceLocation& parent, const std::string& element, const std::string& name,
                         const runtime::ParamValue& value, Diagnostics& diags);

// The values as the file should spell them: the shortest text that reads back as the same float.
std::string formatValues(const std::vector<double>& values, bool integer);

} // namespace ppfx::viewer
