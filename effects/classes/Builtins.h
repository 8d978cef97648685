// Registers the effect library's special pass classes and texture generators. Adding an effect class means a
// new file in this folder and one line in Builtins.cpp: the engine itself does not change.
#pragma once

#include "runtime/Registries.h"

namespace ppfx::effects {

void registerBuiltins(runtime::Registries& registries);

// Per-file registration functions (one per class or generator family).
void registerOldFilm(runtime::Registries& registries);     // OldFilm.cpp: class and film textures
void registerControllers(runtime::Registries& registries); // Controllers.cpp: the original's controller table
void registerAsciiGlyphs(runtime::Registries& registries); // AsciiGlyphs.cpp: the glyph atlas of ASCII
void registerLayerMap(runtime::Registries& registries);    // LayerMap.cpp: the layer texture of Layer

} // namespace ppfx::effects
