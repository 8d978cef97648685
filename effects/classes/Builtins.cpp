#include "classes/Builtins.h"

namespace ppfx::effects {

void registerBuiltins(runtime::Registries& registries) {
    registerOldFilm(registries);
    registerControllers(registries);
    registerAsciiGlyphs(registries);
    registerLayerMap(registries);
}

} // namespace ppfx::effects
