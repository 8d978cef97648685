// What is tuned in the window on top of the files: `set` overrides (applied after the command line's --set,
// as further --set values) and single parameter edits of the widgets and the script's `edit`. A session
// applies both at every (re)load, and a screenshot loads the chain with them, so neither a hot reload nor a
// screenshot loses a tuned value. An edit is forgotten once it is saved into a file.
#pragma once

#include "runtime/ChainLoader.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ppfx::viewer {

// (pass index in the loaded chain, parameter name)
using EditKey = std::pair<int, std::string>;

struct Tuning {
    std::vector<runtime::ParamOverride> overrides; // the command line's --set first, then the script's `set`
    std::map<EditKey, std::vector<double>> edits;

    // Sets every edit whose pass still holds the parameter with as many components (setFloats: the value
    // keeps its origin and pushedBy, which Save needs). Edits that no longer fit the chain are dropped.
    void applyEdits(runtime::LoadedChain& chain);
};

} // namespace ppfx::viewer
