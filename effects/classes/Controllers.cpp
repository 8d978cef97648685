// (being written)
#include "classes/Builtins.h"

namespace ppfx::effects {

void registerControllers(runtime::Registries&) {}

} // namespace ppfx::effects
