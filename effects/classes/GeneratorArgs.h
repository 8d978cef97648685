// Argument checks shared by the texture generators of this folder.
#pragma once

#include "base/Diagnostic.h"

#include <map>
#include <string>

namespace ppfx::effects {

// Reads the only argument a square generator takes, Size (an integer in [4, 4096], fallback when absent); any
// other argument, or a bad Size, is reported as PPM013 naming the generator. False on error.
bool squareSizeArgument(const std::map<std::string, std::string>& args, const std::string& generator,
                        int fallback, int& size, const SourceLocation& where, Diagnostics& diags);

} // namespace ppfx::effects
