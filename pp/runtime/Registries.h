// Registries through which effects extend the engine without touching it: special pass classes (Pass/@Class)
// and procedural texture generators (<Texture Create="...">). Passed explicitly; there is no global instance.
#pragma once

#include "base/Diagnostic.h"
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

// Drives the parameters of one pass per frame (the original's SNMPostProcess* controllers).
class PassController {
public:
    virtual ~PassController() = default;
    // Called before the pass runs in every frame; writes the parameters it owns.
    virtual void update(const FrameTime& time, ParameterBlock& params) = 0;
};

struct PassClassInfo {
    std::string name;
    std::string description;
    std::function<std::unique_ptr<PassController>()> create;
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
