// (being written)
#include "classes/Builtins.h"

namespace ppfx::effects {

void registerAsciiGlyphs(runtime::Registries&) {}

} // namespace ppfx::effects
