// Finds the material file a Pass names. Besides .mat paths, chains written for the original engine name
// effect files (Data/Effects/PostProcess/BloomH.plfx); those resolve to our materials by the rule below, so
// such chains run unchanged.
#pragma once

#include "format/SearchPaths.h"

#include <optional>
#include <string>

namespace ppfx::format {

// The material an original effect name stands for: "BloomH" -> "ColorBloomH"; names that already start with
// "Color" stay ("ColorFilter"); the seed's renamed ones map to their seed names (CombineAdd4 ->
// ColorCombine4, CombineAdd8 -> ColorCombine8, CombineMultiplicate -> ColorCombineMul).
std::string materialNameForEffect(const std::string& effectName);

struct ResolvedMaterial {
    std::string path;      // the .mat file found
    std::string lookedFor; // for .plfx references: "PostProcess/ColorBloomH.mat"
};

// A reference ending in .plfx (any folder) becomes PostProcess/<materialNameForEffect(stem)>.mat, looked up
// beside the chain then in the material roots; anything else is a file path resolved the same way.
std::optional<ResolvedMaterial> resolveMaterial(const std::string& ref, const std::string& baseDir,
                                                const SearchPaths& paths, std::string& lookedFor);

} // namespace ppfx::format
