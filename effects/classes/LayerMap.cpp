// (being written)
#include "classes/Builtins.h"

namespace ppfx::effects {

void registerLayerMap(runtime::Registries&) {}

} // namespace ppfx::effects
