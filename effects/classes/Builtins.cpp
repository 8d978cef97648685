#include "classes/Builtins.h"

namespace ppfx::effects {

void registerBuiltins(runtime::Registries& registries) {
    registerOldFilm(registries);
}

} // namespace ppfx::effects
