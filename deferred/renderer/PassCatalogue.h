// The deferred pass types a scene-renderer file may name, with their parameters (and defaults, from the
// original's attributes, pixellight-behaviour §4), flags and choice attributes. Data, so the file parser,
// `ppfx explain` and the docs read one list; the passes' implementations look their values up by the same
// names.
#pragma once

#include "format/MaterialDef.h"

#include <string>
#include <vector>

namespace ppfx::deferred {

struct PassParameter {
    std::string name;
    format::ParamType type;
    std::vector<double> defaults;
    std::string meaning;
};

// An attribute of the Pass element with a fixed set of values (DepthFog's Mode, GBufferDebug's View).
struct PassChoice {
    std::string name;
    std::vector<std::string> values; // the first is the default
};

struct PassType {
    std::string name; // Type="..."
    std::string description;
    bool enabledByDefault; // in the default scene-renderer file
    std::vector<PassParameter> parameters;
    std::vector<std::string> flags; // names allowed in Flags="A|B"
    std::vector<PassChoice> choices;
};

// The pass types in the seed's order: GBuffer, HBAO, HDAO, Ambient, Glow, Lighting, GodRays, DepthFog,
// EdgeAA, DOF, EndHDR, GBufferDebug.
const std::vector<PassType>& passCatalogue();
const PassType* findPassType(std::string_view name);

} // namespace ppfx::deferred
