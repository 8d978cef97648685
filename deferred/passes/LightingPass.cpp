// Lighting: one additive fullscreen draw per light that can contribute (reference §4.9), with the variant of
// its type, scissored to the screen rectangle of the light's range. Left out when the scene has no such
// light.
#include "gpu/Uniforms.h"
#include "passes/PassRegistry.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <set>

namespace ppfx::deferred {

namespace {

Defines definesFor(const SceneLight& l, const RendererPassDef& def) {
    Defines d;
    auto add = [&](const char* n) { d.emplace_back(n, "1"); };
    switch (l.type) {
    case LightType::Directional:
        add("DIRECTIONAL");
        break;
    case LightType::Point:
        add("POINT");
        if (l.projectiveTexture.present() && !def.hasFlag("NoProjectivePointLights")) {
            add("PROJECTIVE_POINT");
        }
        break;
    case LightType::Spot:
        add("SPOT");
        if (l.outerConeAngle > l.innerConeAngle) {
            add("SPOT_SMOOTH");
        }
        if (l.projectiveTexture.present() && !def.hasFlag("NoProjectiveSpotLights")) {
            add("PROJECTIVE_SPOT");
        }
        break;
    }
    const auto att = def.choices.find("Attenuation");
    if (l.type != LightType::Directional && att != def.choices.end() && att->second == "Linear") {
        add("ATTENUATION_LINEAR");
    }
    for (const char* flag :
         {"NoAlbedo", "NoSpecular", "NoSpecularColor", "NoSpecularExponent", "NoDiscard"}) {
        if (def.hasFlag(flag)) {
            std::string name;
            for (const char* c = flag; *c != '\0'; ++c) {
                if (std::isupper(static_cast<unsigned char>(*c)) && !name.empty()) {
                    name += '_';
                }
                name += static_cast<char>(std::toupper(static_cast<unsigned char>(*c)));
            }
            d.emplace_back(name, "1"); // NoSpecularColor -> NO_SPECULAR_COLOR
        }
    }
    if (def.hasFlag("AmbientOcclusion")) {
        add("AMBIENT_OCCLUSION");
    }
    return d;
}

void plan(const PlanContext& ctx, PassPlan& p) {
    if (ctx.features.lights() == 0) {
        p.runs = false;
        p.reason = ctx.scene.lights().empty() ? "the scene has no lights"
                                              : "every light of the scene is black or has intensity 0";
        return;
    }
    std::set<std::string> names;
    for (const SceneLight& l : ctx.scene.lights()) {
        if (lightContributes(l)) {
            names.insert(definesText(definesFor(l, ctx.def)));
        }
    }
    p.variants.assign(names.begin(), names.end());
    p.gbufferReads = kReadRT1;
    if (!ctx.def.hasFlag("NoAlbedo") || ctx.def.hasFlag("AmbientOcclusion")) {
        p.gbufferReads |= kReadRT0;
    }
    if (!ctx.def.hasFlag("NoSpecular")) {
        p.gbufferReads |= kReadRT2;
    }
}

struct Rect {
    int x0, y0, x1, y1; // pixels, [x0, x1) x [y0, y1)
    [[nodiscard]] bool empty() const { return x1 <= x0 || y1 <= y0; }
};

// The pixels a point or spot light with a range can reach (the original's per-light scissor): the screen
// rectangle of its range sphere's view-space bounding box. nullopt means the whole image (directional lights,
// unlimited range, or a box reaching behind the near plane, where the projection folds over).
std::optional<Rect> lightRect(const SceneLight& l, const CameraState& cam, int width, int height) {
    if (l.type == LightType::Directional || !(l.range > 0.0f)) {
        return std::nullopt;
    }
    const glm::vec3 c = glm::vec3(cam.view * glm::vec4(l.position, 1.0f));
    const float r = l.range;
    if (c.z + r > -cam.zNear) {
        return std::nullopt;
    }
    glm::vec2 lo(1e30f);
    glm::vec2 hi(-1e30f);
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 p = c + glm::vec3((k & 1) ? r : -r, (k & 2) ? r : -r, (k & 4) ? r : -r);
        const glm::vec4 clip = cam.projection * glm::vec4(p, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        lo = glm::min(lo, ndc);
        hi = glm::max(hi, ndc);
    }
    // One pixel of margin for the rasteriser's rounding; clamped to the image.
    Rect rect;
    rect.x0 = std::max(0, static_cast<int>(std::floor((lo.x * 0.5f + 0.5f) * width)) - 1);
    rect.y0 = std::max(0, static_cast<int>(std::floor((lo.y * 0.5f + 0.5f) * height)) - 1);
    rect.x1 = std::min(width, static_cast<int>(std::ceil((hi.x * 0.5f + 0.5f) * width)) + 1);
    rect.y1 = std::min(height, static_cast<int>(std::ceil((hi.y * 0.5f + 0.5f) * height)) + 1);
    return rect;
}

class LightingPass final : public DeferredPass {
public:
    struct LightDraw {
        const SceneLight* light;
        const gpu::Program* program;
    };
    LightingPass(std::vector<LightDraw> draws, bool gammaCorrection)
        : draws_(std::move(draws)), gammaCorrection_(gammaCorrection) {}

    void render(FrameState& f) override {
        f.targets.current().bindForDrawing();
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        glBlendEquation(GL_FUNC_ADD);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
        for (const LightDraw& d : draws_) {
            const gpu::Program& p = *d.program;
            const SceneLight& l = *d.light;
            glUseProgram(p.get());
            bindTexture(p, "uRT0", 0, f.targets.rt(0));
            bindTexture(p, "uRT1", 1, f.targets.rt(1));
            bindTexture(p, "uRT2", 2, f.targets.rt(2));
            setUniform(p, "ppfx_RayScale", f.camera.rayScale);
            setUniform(p, "ppfx_RayOffset", f.camera.rayOffset);
            setUniform(p, "uOrthographic", f.camera.orthographic ? 1 : 0);
            setUniform(p, "uLightColour", l.colour * l.intensity);
            setUniform(p, "uLightPosition", glm::vec3(f.camera.view * glm::vec4(l.position, 1.0f)));
            setUniform(p, "uLightDirection", glm::normalize(glm::mat3(f.camera.view) * l.direction));
            setUniform(p, "uRange", l.range);
            setUniform(p, "uCosOuter", std::cos(l.outerConeAngle));
            setUniform(p, "uCosInner", std::cos(l.innerConeAngle));
            const glm::mat4 lightFromView = glm::inverse(l.world) * f.camera.inverseView;
            if (l.type == LightType::Spot) {
                // The projector's frustum is the outer cone; its far plane does not clip (only w > 0 does).
                const float far = l.range > 0.0f ? l.range : 1e4f;
                const glm::mat4 proj = glm::perspective(2.0f * l.outerConeAngle, 1.0f, far * 1e-4f, far);
                setUniform(p, "uViewToLight", proj * lightFromView);
            } else {
                setUniform(p, "uViewToLight", lightFromView);
            }
            if (l.projectiveTexture.present()) {
                // sRGB-decoded as the seed says, unless NoGammaCorrection: then the texels as stored.
                TextureSlot slot = l.projectiveTexture;
                slot.srgb = slot.srgb && gammaCorrection_;
                bindTexture(p, "uProjectiveMap", 3, f.gpu.texture(slot));
            }
            const std::optional<Rect> r = lightRect(l, f.camera, f.targets.width(), f.targets.height());
            if (r && r->empty()) {
                continue; // the light's range is off screen
            }
            if (r) {
                glEnable(GL_SCISSOR_TEST);
                glScissor(r->x0, r->y0, r->x1 - r->x0, r->y1 - r->y0);
            }
            drawFullscreen(f);
            glDisable(GL_SCISSOR_TEST);
        }
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDisable(GL_BLEND);
    }

private:
    std::vector<LightDraw> draws_;
    bool gammaCorrection_;
};

std::unique_ptr<DeferredPass> create(PassSetup& s) {
    std::vector<LightingPass::LightDraw> draws;
    for (const SceneLight& l : s.scene.lights()) {
        if (!lightContributes(l)) {
            continue;
        }
        const gpu::Program* p =
            s.shaders.get("deferred/screen.vert", "deferred/Lighting.frag", definesFor(l, s.def), s.diags);
        if (p == nullptr) {
            return nullptr;
        }
        draws.push_back({&l, p});
    }
    return std::make_unique<LightingPass>(std::move(draws), !s.def.hasFlag("NoGammaCorrection"));
}

} // namespace

void registerLightingPass(PassRegistry& r) {
    r.add({"Lighting", plan, create});
}

} // namespace ppfx::deferred
