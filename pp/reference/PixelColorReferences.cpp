// References of the PixelColor family (being written).
#include "reference/Reference.h"

namespace ppfx::reference {

void registerPixelColorReferences(ReferenceRegistry&) {}

} // namespace ppfx::reference
