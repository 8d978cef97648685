// The parameter values of one pass instance: a copy of its material's values, then the .pp overrides, --set
// and the special class's per-frame updates. Definitions stay untouched, so two passes of one material never
// share.
#pragma once

#include "format/MaterialDef.h"

#include <map>
#include <string>
#include <vector>

namespace ppfx::runtime {

struct ParamValue {
    format::ParamType type = format::ParamType::Float;
    std::vector<double> values;
    format::TextureSource texture; // Texture parameters
    SourceLocation origin;         // where the value was last set (file of the material, .pp or "--set")
    // The controller (index into LoadedChain::controllers) whose load-time push set this value last; -1 when
    // none did. A pushed value is pushed again at every load whatever `origin` says, so a value tuned here
    // belongs in that controller's attributes (the viewer's Save). A later set() (a pass --set) clears it.
    int pushedBy = -1;
};

class ParameterBlock {
public:
    static ParameterBlock fromMaterial(const format::MaterialDef& def);

    [[nodiscard]] const ParamValue* find(const std::string& name) const;
    [[nodiscard]] bool has(const std::string& name) const { return find(name) != nullptr; }
    // Sets or adds a value. A new name gets the given type; an existing one keeps its type and must match.
    // Returns false (with a message) on type or count mismatch.
    bool set(const std::string& name, const ParamValue& value, std::string& problem);
    // Convenience for controllers and the runtime: sets a float-typed value, adding it as Float..Float4 if
    // absent. Keeps the value's origin; marks it pushedBy the controller given to markPushes, if any.
    void setFloats(const std::string& name, std::vector<double> values);
    // While controller >= 0, setFloats records it as the value's pushedBy (configureControllers brackets each
    // controller's pushes with it; -1 ends the bracket).
    void markPushes(int controller) { pushing_ = controller; }
    [[nodiscard]] double scalar(const std::string& name, double fallback) const;
    [[nodiscard]] const std::map<std::string, ParamValue>& all() const { return values_; }

private:
    std::map<std::string, ParamValue> values_;
    int pushing_ = -1;
};

} // namespace ppfx::runtime
