#include "classes/GeneratorArgs.h"

#include <cstdlib>

namespace ppfx::effects {

bool squareSizeArgument(const std::map<std::string, std::string>& args, const std::string& generator,
                        int fallback, int& size, const SourceLocation& where, Diagnostics& diags) {
    size = fallback;
    for (const auto& [k, v] : args) {
        if (k != "Size") {
            diags.error("PPM013", where,
                        "unknown argument '" + k + "' of " + generator + " (only Size is known)");
            return false;
        }
        char* end = nullptr;
        const long s = std::strtol(v.c_str(), &end, 10);
        if (end == v.c_str() || *end != '\0' || s < 4 || s > 4096) {
            diags.error("PPM013", where,
                        generator + ": Size must be an integer in [4, 4096], got '" + v + "'");
            return false;
        }
        size = static_cast<int>(s);
    }
    return true;
}

} // namespace ppfx::effects
