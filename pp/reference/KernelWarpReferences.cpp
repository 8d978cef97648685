// References of the KernelWarp family (being written).
#include "reference/Reference.h"

namespace ppfx::reference {

void registerKernelWarpReferences(ReferenceRegistry&) {}

} // namespace ppfx::reference
