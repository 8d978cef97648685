// The immutable definition of a .pp chain, as parsed (materials are loaded later, by the loader).
#pragma once

#include "base/Diagnostic.h"
#include "format/MaterialDef.h"
#include "format/TextureFormat.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::format {

struct PassDef {
    std::string materialRef;             // Material attribute as written
    std::string materialPath;            // resolved file
    std::string className;               // Class attribute, empty when none
    std::optional<TextureFormat> format; // extension: per-pass TextureFormat override
    std::vector<ParameterDef> overrides; // extension: parameter elements inside <Pass>
    SourceLocation location;
    SourceLocation materialLocation; // the Material attribute
    SourceLocation classLocation;
};

// A special class attached to the chain: by <Pass Class="..."> (the seed's form; no attributes) or by the
// extension <Controller Class="..."> whose parameter-style children set the class's attributes.
struct ControllerDef {
    std::string className;
    std::vector<ParameterDef> attributes;
    int pass = -1; // index of the Pass naming it, -1 for a <Controller> element
    SourceLocation location;
    SourceLocation classLocation;
};

struct ChainDef {
    std::string path;
    std::vector<ControllerDef> controllers;       // in document order
    TextureFormat format = TextureFormat::R8G8B8; // the seed's default
    std::vector<PassDef> passes;
};

} // namespace ppfx::format
