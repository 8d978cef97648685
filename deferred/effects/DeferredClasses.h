// The special pass classes the deferred core contributes to the effect library: PostProcessEndHDR, the
// renderer's EndHDR (log-average luminance, adaptation, bloom, Reinhard) for any HDR image a chain processes.
#pragma once

#include "reference/Reference.h"
#include "runtime/Registries.h"

namespace ppfx::deferred {

void registerDeferredClasses(runtime::Registries& registries);
// Their materials' float64 references (EndHdrReference.cpp).
void registerDeferredReferences(reference::ReferenceRegistry& registry);

} // namespace ppfx::deferred
