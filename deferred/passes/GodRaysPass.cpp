// GodRays: light shafts from the self-illuminated parts (reference §4.11). Left out when nothing emits, the
// colour is black or there are no samples.
#include "gpu/Uniforms.h"
#include "passes/PassRegistry.h"

#include <algorithm>

namespace ppfx::deferred {

namespace {

// The march is a loop in the shader; beyond this many samples the rays cannot change visibly (Decay^N is
// tiny) but the cost keeps growing, so larger values are clamped (documented in docs/formats.md).
constexpr int kMaxSamples = 512;

glm::vec3 colourOf(const RendererPassDef& def) {
    return {passValue(def, "Color", 0), passValue(def, "Color", 1), passValue(def, "Color", 2)};
}

void plan(const PlanContext& ctx, PassPlan& p) {
    const glm::vec3 c = colourOf(ctx.def);
    if (!ctx.features.selfIllumination) {
        p.runs = false;
        p.reason = "nothing in the scene is self-illuminated (no emissive colour or light map)";
    } else if (!(c.r > 0.0f || c.g > 0.0f || c.b > 0.0f)) {
        p.runs = false;
        p.reason = "Color is black";
    } else if (passValue(ctx.def, "NumberOfSamples") < 1.0) {
        p.runs = false;
        p.reason = "NumberOfSamples is 0";
    } else {
        p.variants.push_back(ctx.def.hasFlag("NoDiscard") ? "NO_DISCARD" : "(plain)");
        p.gbufferReads = kReadRT3;
    }
}

class GodRaysPass final : public DeferredPass {
public:
    GodRaysPass(const gpu::Program& p, const RendererPassDef& def)
        : program_(p), blend_(!def.hasFlag("NoBlending")) {
        samples_ = std::clamp(static_cast<int>(passValue(def, "NumberOfSamples")), 1, kMaxSamples);
        density_ = static_cast<float>(std::max(passValue(def, "Density"), 1.17549435e-38));
        weight_ = static_cast<float>(passValue(def, "Weight"));
        decay_ = static_cast<float>(passValue(def, "Decay"));
        position_ = {passValue(def, "LightPosition", 0), passValue(def, "LightPosition", 1)};
        colour_ = colourOf(def);
    }

    void render(FrameState& f) override {
        f.targets.current().bindForDrawing();
        if (blend_) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
            glBlendEquation(GL_FUNC_ADD);
        }
        glUseProgram(program_.get());
        bindTexture(program_, "uRT3", 0, f.targets.rt(3));
        setUniform(program_, "uLightPixel", position_ * glm::vec2(f.targets.width(), f.targets.height()));
        setUniform(program_, "uSamples", samples_);
        setUniform(program_, "uDensity", density_);
        setUniform(program_, "uWeight", weight_);
        setUniform(program_, "uDecay", decay_);
        setUniform(program_, "uColour", colour_);
        drawFullscreen(f);
        glDisable(GL_BLEND);
    }

private:
    const gpu::Program& program_;
    bool blend_;
    int samples_ = 20;
    float density_ = 0.3f;
    float weight_ = 0.2f;
    float decay_ = 0.9f;
    glm::vec2 position_{0.5f};
    glm::vec3 colour_{0.15f};
};

std::unique_ptr<DeferredPass> create(PassSetup& s) {
    Defines d;
    if (s.def.hasFlag("NoDiscard")) {
        d.emplace_back("NO_DISCARD", "1");
    }
    const gpu::Program* p = s.shaders.get("deferred/screen.vert", "deferred/GodRays.frag", d, s.diags);
    if (p == nullptr) {
        return nullptr;
    }
    return std::make_unique<GodRaysPass>(*p, s.def);
}

} // namespace

void registerGodRaysPass(PassRegistry& r) {
    r.add({"GodRays", plan, create});
}

} // namespace ppfx::deferred
