// Parse stage of .pp files: text -> ChainDef, with every problem reported at once (SPEC §2).
#pragma once

#include "format/ChainDef.h"
#include "format/SearchPaths.h"

#include <functional>
#include <optional>

namespace ppfx::format {

// Tells the parser whether a Pass/@Class names a registered special class (the registry lives in the runtime;
// the parser only needs the yes/no and the list for the message).
struct ClassNames {
    std::function<bool(std::string_view)> known;
    std::vector<std::string> all;
    // Checks a <Controller> attribute: empty when the class has it with that type, else what is wrong.
    std::function<std::string(std::string_view cls, std::string_view attribute, ParamType type)>
        checkAttribute;
};

std::optional<ChainDef> parseChainFile(const std::string& path, const SearchPaths& paths,
                                       const ClassNames& classes, Diagnostics& diags);
std::optional<ChainDef> parseChainText(const std::string& path, const std::string& text,
                                       const SearchPaths& paths, const ClassNames& classes,
                                       Diagnostics& diags);

} // namespace ppfx::format
