#include "renderer/RenderPlan.h"

#include "gpu/RenderTarget.h"

namespace ppfx::deferred {

TargetSpec targetSpec(std::string name, int width, int height, unsigned internalFormat) {
    TargetSpec t;
    t.name = std::move(name);
    t.width = width;
    t.height = height;
    t.format = formatName(internalFormat);
    t.bytes =
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * bytesPerTexel(internalFormat);
    return t;
}

const PassPlan* RenderPlan::find(std::string_view type) const {
    for (const PassPlan& p : passes) {
        if (p.type == type) {
            return &p;
        }
    }
    return nullptr;
}

bool RenderPlan::runs(std::string_view type) const {
    const PassPlan* p = find(type);
    return p != nullptr && p->runs;
}

std::size_t RenderPlan::totalBytes() const {
    std::size_t n = 0;
    for (const TargetSpec& t : shared) {
        n += t.bytes;
    }
    for (const PassPlan& p : passes) {
        if (p.runs) {
            for (const TargetSpec& t : p.targets) {
                n += t.bytes;
            }
        }
    }
    return n;
}

double passValue(const RendererPassDef& def, std::string_view name, int component) {
    const format::ParameterDef* p = def.parameter(name);
    if (p == nullptr || component >= static_cast<int>(p->values.size())) {
        return 0.0;
    }
    return p->values[static_cast<std::size_t>(component)];
}

} // namespace ppfx::deferred
