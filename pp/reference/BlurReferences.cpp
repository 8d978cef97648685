// References of the Blur family (being written).
#include "reference/Reference.h"

namespace ppfx::reference {

void registerBlurReferences(ReferenceRegistry&) {}

} // namespace ppfx::reference
