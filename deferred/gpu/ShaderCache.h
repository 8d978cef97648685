// Builds the deferred passes' programs from shaders/deferred/ with their #define variants, once per distinct
// (vertex, fragment, defines) triple, and remembers what it compiled so `ppfx explain` and the viewer can
// list the variants a scene really needed.
#pragma once

#include "base/Diagnostic.h"
#include "format/SearchPaths.h"
#include "gpu/Program.h"

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace ppfx::deferred {

using Defines = std::vector<std::pair<std::string, std::string>>;

class ShaderCache {
public:
    explicit ShaderCache(format::SearchPaths paths) : paths_(std::move(paths)) {}

    // Paths relative to the shader roots ("deferred/GBuffer.frag"). Returns nullptr after reporting the
    // preprocess, compile or link errors; the failure is cached too, so it is reported once.
    const gpu::Program* get(const std::string& vertex, const std::string& fragment, const Defines& defines,
                            Diagnostics& diags);

    struct Compiled {
        std::string vertex;
        std::string fragment;
        Defines defines;
    };
    [[nodiscard]] const std::vector<Compiled>& compiled() const { return compiled_; }

private:
    using Key = std::tuple<std::string, std::string, Defines>;
    format::SearchPaths paths_;
    std::map<Key, std::unique_ptr<gpu::Program>> programs_;
    std::vector<Compiled> compiled_;
};

// "A=1 B=1" for messages.
std::string definesText(const Defines& d);

} // namespace ppfx::deferred
