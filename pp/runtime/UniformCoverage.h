// Parameters meet uniforms: the two commonest mistakes of an effect author, which the GL API lets pass in
// silence. A parameter whose name no uniform of its shaders has (a typo, "Softnes") changes nothing
// (PPS013, at the parameter's element); a uniform that no parameter, no class and not the runtime sets keeps
// GL's 0 (a missing "Tint" gives a black picture) (PPS014, at the declaration). Both are warnings with a
// "did you mean" to the nearest name on the other side. The shaders are read from their preprocessed text
// (shader/UniformScan.h): no GPU needed, so `ppfx check` says the same with and without one.
#pragma once

#include "base/Diagnostic.h"
#include "format/MaterialDef.h"
#include "format/SearchPaths.h"
#include "runtime/ChainLoader.h"
#include "runtime/Registries.h"

namespace ppfx::runtime {

// Every pass of a loaded chain with its own values (material, overrides, --set, controller pushes and one
// frame of the classes' per-frame updates). A material used by several passes is reported once per fault.
void checkUniformCoverage(const LoadedChain& chain, const format::SearchPaths& paths, Diagnostics& diags);

} // namespace ppfx::runtime
