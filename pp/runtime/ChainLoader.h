// Load stage: one or more .pp files -> passes with their materials parsed and their parameter blocks built
// (material values, then the .pp's parameter overrides, then --set). Everything is in memory afterwards.
#pragma once

#include "format/ChainDef.h"
#include "format/SearchPaths.h"
#include "runtime/ParameterBlock.h"
#include "runtime/Registries.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::runtime {

struct LoadedPass {
    format::PassDef def;
    std::string chainPath;
    std::shared_ptr<const format::MaterialDef> material; // shared, immutable
    format::TextureFormat format = format::TextureFormat::R8G8B8;
    ParameterBlock params;                  // this instance's own values
    [[nodiscard]] std::string name() const; // material file stem, e.g. "ColorInverse"
};

struct LoadedChain {
    std::vector<format::ChainDef> chains;
    std::vector<LoadedPass> passes; // all chains' passes in order
};

// A --set override: TARGET.PARAM=VALUE where TARGET is a material stem (every pass of that material) or a
// 0-based pass index.
struct ParamOverride {
    std::string target;
    std::string param;
    std::string value;
};

// Parses "Target.Param=value". False with a message when malformed.
bool parseOverride(const std::string& text, ParamOverride& out, std::string& problem);

std::optional<LoadedChain> loadChains(const std::vector<std::string>& chainFiles,
                                      const format::SearchPaths& paths, const Registries& registries,
                                      const std::vector<ParamOverride>& overrides, Diagnostics& diags);

// Applies one override to the chain (also used by the viewer). Reports PPR007 and returns false on error.
bool applyOverride(LoadedChain& chain, const ParamOverride& o, Diagnostics& diags);

} // namespace ppfx::runtime
