#include "viewer/Tuning.h"

namespace ppfx::viewer {

void Tuning::applyEdits(runtime::LoadedChain& chain) {
    for (auto it = edits.begin(); it != edits.end();) {
        const auto pass = static_cast<std::size_t>(it->first.first);
        runtime::ParameterBlock* params = pass < chain.passes.size() ? &chain.passes[pass].params : nullptr;
        const runtime::ParamValue* v = params != nullptr ? params->find(it->first.second) : nullptr;
        if (v == nullptr || v->values.size() != it->second.size()) {
            it = edits.erase(it); // the reloaded chain changed shape: the edit has nothing to tune
            continue;
        }
        params->setFloats(it->first.second, it->second);
        ++it;
    }
}

} // namespace ppfx::viewer
