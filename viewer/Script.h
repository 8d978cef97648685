// Scripted use of the viewer, for tests and batch checks: one command per line, run in order, each after
// the frame it waits for. Lines: `frames N` (render N more frames), `screenshot FILE` (the chain's output as
// `ppfx apply` would write it, at the current frame), `copy SRC DST` (replace a file, e.g. to edit a material
// on disk), `wait-reload [SECONDS]` (render until the watcher has reloaded, at most SECONDS, default 2),
// `status FILE` (JSON: reloads, failed reloads, the overlay's text), `probe X Y FILE` (JSON: the input's and
// the output's values at pixel X, Y counted from the top-left, with NaN/Inf flags), `set TARGET.PARAM=V...`
// (one more --set: the chain reloads with it), `edit PASS.PARAM=V,...` (as a widget edit), `save`, `layout
// FILE` (JSON: each panel's rectangle and the labels it cuts off), `resize W H` (the window, as a user
// would), `gbuffer-view NAME|image`, `pass TYPE on|off`, `bypass PASS on|off`, `drop PATH`, `quit`. Blank
// lines and lines starting with # are ignored.
#pragma once

#include "base/Diagnostic.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::viewer {

struct ScriptCommand {
    std::string verb;
    std::vector<std::string> args;
    int line = 0;
};

// Reports PPR011 for unknown verbs or wrong argument counts (file:line).
std::optional<std::vector<ScriptCommand>> readScript(const std::string& path, Diagnostics& diags);

} // namespace ppfx::viewer
