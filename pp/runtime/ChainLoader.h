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

// A special class attached to one chain, with its attributes resolved (class defaults, then the .pp, then
// --set).
struct LoadedController {
    std::string className;
    const PassClassInfo* info =
        nullptr; // in the Registries given to loadChains (which must outlive the chain)
    ParameterBlock attributes;
    int firstPass = 0; // its chain's passes: [firstPass, firstPass + passCount) of LoadedChain::passes
    int passCount = 0;
    int pass = -1; // ControllerDef::pass: the Pass (in its chain) naming the class; -1 for a <Controller>
    SourceLocation location;
};

struct LoadedChain {
    std::vector<format::ChainDef> chains;
    std::vector<LoadedPass> passes; // all chains' passes in order
    std::vector<LoadedController> controllers;

    // The passes a controller acts on, as pointers into passes (valid until passes is resized).
    [[nodiscard]] ControllerScope scopeOf(const LoadedController& c);
    // The first chain file, for errors of the whole chain (its memory, its targets); empty when none.
    [[nodiscard]] SourceLocation location() const;
};

// The static part of every controller: the EffectWeight rule (1 on every pass but the chain's last, which
// gets the controller's EffectWeight), then the class's own pushes. Every value a controller sets records the
// controller's index (ParamValue::pushedBy). loadChains calls it; call it again after changing attributes.
void configureControllers(LoadedChain& chain);

// A --set override: TARGET.PARAM=VALUE where TARGET is a material stem (every pass of that material), a
// 0-based pass index, or a special class name (an attribute of every controller of that class).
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

// The channels an output file gets from this chain (`ppfx apply` and the viewer's screenshot): 4 when the
// input has alpha, the last pass's format keeps it (not R8G8B8) and the file type stores it; else 3.
int outputChannels(const LoadedChain& chain, int inputChannels, const std::string& outputPath);

// Applies one override to the chain (also used by the viewer). Reports PPR007 and returns false on error.
bool applyOverride(LoadedChain& chain, const ParamOverride& o, Diagnostics& diags);

} // namespace ppfx::runtime
