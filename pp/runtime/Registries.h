// Registries through which effects extend the engine without touching it: special pass classes (Pass/@Class)
// and procedural texture generators (<Texture Create="...">). Passed explicitly; there is no global instance.
#pragma once

#include "base/Diagnostic.h"
#include "format/MaterialDef.h"
#include "format/SearchPaths.h"
#include "image/Image.h"
#include "runtime/ParameterBlock.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::runtime {

// The deterministic clock: the same values give the same pixels.
struct FrameTime {
    double time = 0.0;      // seconds since the sequence started
    double dt = 1.0 / 25.0; // seconds per frame
    long long frame = 0;    // frame index
    std::uint64_t seed = 0; // for anything random
};

// The passes a controller acts on: those of the .pp file it is declared in, in order (P[0], P[1], ...).
struct ControllerScope {
    std::vector<ParameterBlock*> passes;

    // "all X": every pass whose parameters hold X (the original's rule). Returns how many were set.
    int setAll(const std::string& name, const std::vector<double>& values) const;
    // "P[i].X": pass i, when it holds X (or always, for the scale annotations).
    void setPass(std::size_t i, const std::string& name, const std::vector<double>& values) const;
    // P[i].ScaleX/ScaleY.
    void setScale(std::size_t i, double sx, double sy) const;
};

// A controller's attribute: a typed value with a default, settable in the .pp (<Controller> children) and
// with
// --set CLASS.ATTRIBUTE=VALUE.
struct AttributeDef {
    std::string name;
    format::ParamType type = format::ParamType::Float;
    std::vector<double> defaults;
    std::string description;
};

// The per-frame part of a controller (timers). The static part (scales, same-name pushes, the EffectWeight
// rule) runs once at load, in PassClassInfo::configure, so plans and `ppfx explain` already see it.
class PassController {
public:
    virtual ~PassController() = default;
    virtual void update(const FrameTime& time, const ParameterBlock& attributes,
                        const ControllerScope& scope) = 0;
};

// GPU work of a special class for its pass, before the pass draws: measurements of the pass's input that
// become parameters, and textures it renders for the pass's shader (EndHDR's log-average luminance and
// bloom). Only a class named by Pass/@Class gets one, for that pass. The GL context is current in both calls;
// a hook may change any GL state (the runtime sets its own again afterwards).
class PassGpuHook {
public:
    virtual ~PassGpuHook() = default;
    // Once the chain is planned: the size of the pass's SourceColor and the pass's parameters. Returns false
    // after reporting errors (shader compilation).
    virtual bool prepare(int sourceWidth, int sourceHeight, const ParameterBlock& params,
                         const format::SearchPaths& paths, Diagnostics& diags) = 0;
    // Before every draw of the pass: may change params (this frame's copy) and add textures by sampler
    // name (GL texture names, sampled with their own filtering).
    virtual void beforeDraw(unsigned sourceTexture, const FrameTime& time, ParameterBlock& params,
                            std::vector<std::pair<std::string, unsigned>>& textures) = 0;
    // The sampler names beforeDraw supplies, which the material therefore need not declare.
    [[nodiscard]] virtual std::vector<std::string> providedTextures() const { return {}; }
    // The pass's parameters the hook reads itself rather than through a uniform of the same name, so
    // `ppfx check` does not call them unused (runtime/UniformCoverage.h).
    [[nodiscard]] virtual std::vector<std::string> readParameters() const { return {}; }
};

// A special pass class (the original's SNMPostProcess* controllers). Named by Pass/@Class or <Controller
// Class>.
struct PassClassInfo {
    std::string name;
    std::string description;
    std::vector<AttributeDef> attributes; // EffectWeight (Float, 1) is added to every class by the registry
    // Static pushes from the attributes into the scope's passes; may be empty.
    std::function<void(const ParameterBlock& attributes, const ControllerScope& scope)> configure;
    // The per-frame part; may be empty.
    std::function<std::unique_ptr<PassController>()> create;
    // GPU work for a pass that names the class; may be empty.
    std::function<std::unique_ptr<PassGpuHook>()> gpu;
};

class PassClassRegistry {
public:
    void add(PassClassInfo info);
    [[nodiscard]] const PassClassInfo* find(std::string_view name) const;
    [[nodiscard]] std::vector<std::string> names() const;

private:
    std::map<std::string, PassClassInfo, std::less<>> classes_;
};

// Makes an RGBA8 texture from its arguments (the Texture element's other attributes) and the run's seed.
// Reports bad arguments as diagnostics at `where` and returns nothing.
using TextureGenerator =
    std::function<std::optional<image::Image>(const std::map<std::string, std::string>& args,
                                              std::uint64_t seed, const SourceLocation& where, Diagnostics&)>;

struct TextureGeneratorInfo {
    std::string name;
    std::string description;
    TextureGenerator generate;
};

class TextureGeneratorRegistry {
public:
    void add(TextureGeneratorInfo info);
    [[nodiscard]] const TextureGeneratorInfo* find(std::string_view name) const;
    [[nodiscard]] std::vector<std::string> names() const;

private:
    std::map<std::string, TextureGeneratorInfo, std::less<>> generators_;
};

struct Registries {
    PassClassRegistry classes;
    TextureGeneratorRegistry textures;
};

} // namespace ppfx::runtime
