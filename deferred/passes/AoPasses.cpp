// HBAO and HDAO: screen-space ambient occlusion into RT0.a (reference §4.4-4.6), for Ambient (and Lighting
// with its AmbientOcclusion flag) to multiply by. Both share the original's SRPDeferredSSAO frame: the AO
// is rendered into a reduced target, then a cross-bilateral blur in two separable passes brings it to full
// size and writes RT0.a; with NoBlur the AO shader writes RT0.a itself, at full size (a reduced result
// could not land in RT0 without an upsampling pass, which is what the blur is).
//
// Decisions on the original's defects (reference §4.4-4.6, §5):
// - HBAO NumberOfDirections works (its attribute had no effect there): the shader marches that many
//   directions and the random rotations are built for it.
// - HDAO's gather count follows the ring count, as in AMD's sample: min(NumberOfRingGathers, 2/6/12/20 for
//   1-4 rings), so NumberOfRingGathers can only leave out the outermost gathers; the occlusion is
//   normalized by the weights of the gathers actually taken, so no combination over- or under-normalizes.
//   Its kernel scale (image size / 1024x768) is kept at 1 or more, see HdaoPass.
// - The blur steps one full-size texel for depth and AO alike (the original stepped two for the AO on a
//   half-size input); BlurRadius is in full-size pixels as the parameter says.
// - Background pixels (depth 0) get AO 1 in every pass, and never take part as occluders or blur taps;
//   every value is finite and in [0,1] (the original let NaN and values above 1 through to FP16 RT0.a).
// - AngleBias is clamped to [0, 89] degrees (90 made the contrast 1 / (1 - sin 90) infinite), SceneScale 0
//   gives a finite blur sharpness, the HBAO falloff is not allowed below 0 (Attenuation > 1 would turn
//   occlusion into "un-occlusion").
#include "gpu/Uniforms.h"
#include "passes/PassRegistry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <random>
#include <vector>

namespace ppfx::deferred {

namespace {

constexpr const char* kVertex = "deferred/screen.vert";
constexpr const char* kBlurFragment = "deferred/BilateralBlur.frag";

// R8 for the AO target and the blur intermediate (the original's L8): AO is a factor in [0,1] that only
// scales the ambient term, so 1/255 steps are below what shows after the blur; the unorm store clamps to
// [0,1] for free; and it is half the memory and bandwidth of R16F. The final value lands in RT0.a, which
// has the GBuffer's float precision.
constexpr GLenum kAoFormat = GL_R8;
constexpr int kRandomSize = 64;
constexpr double kPi = 3.14159265358979323846;

double resolutionScale(const RendererPassDef& def) {
    return passValue(def, "ResolutionScale");
}

bool scaleRuns(const RendererPassDef& def) {
    return resolutionScale(def) > 0.0; // NaN does not run either
}

// The size the AO shader renders at: the reduced target with the blur, the GBuffer's size without.
struct AoShape {
    bool blur = true;
    int width = 0;
    int height = 0;
};

AoShape shapeOf(const RendererPassDef& def, int width, int height) {
    AoShape s;
    s.blur = !def.hasFlag("NoBlur");
    s.width = width;
    s.height = height;
    if (s.blur) {
        const double scale = std::min(resolutionScale(def), 1.0);
        s.width = std::max(1, static_cast<int>(std::floor(width * scale)));
        s.height = std::max(1, static_cast<int>(std::floor(height * scale)));
    }
    return s;
}

Defines aoDefines(const RendererPassDef& def) {
    Defines d;
    if (!def.hasFlag("NoNormals")) {
        d.emplace_back("NORMALS", "1");
    }
    if (!def.hasFlag("NoBlur")) {
        d.emplace_back("BLUR", "1");
    }
    return d;
}

void planAo(const PlanContext& ctx, PassPlan& p, const std::string& fragment) {
    if (!scaleRuns(ctx.def)) {
        p.runs = false;
        p.reason = "ResolutionScale <= 0";
        return;
    }
    const AoShape s = shapeOf(ctx.def, ctx.width, ctx.height);
    p.variants.push_back(fragment + ": " + definesText(aoDefines(ctx.def)));
    if (s.blur) {
        p.variants.push_back("BilateralBlur.frag: " + definesText({}));
        p.targets.push_back(targetSpec(p.type + ".ao", s.width, s.height, kAoFormat));
        p.targets.push_back(targetSpec(p.type + ".blur", ctx.width, ctx.height, kAoFormat));
    }
    p.gbufferReads = kReadRT1 | kReadRT0; // RT0: it writes RT0.a, so the target must exist
}

void planHbao(const PlanContext& ctx, PassPlan& p) {
    planAo(ctx, p, "HBAO.frag");
    if (p.runs) {
        p.targets.push_back(targetSpec("HBAO.random", kRandomSize, kRandomSize, GL_RGBA32F));
    }
}

void planHdao(const PlanContext& ctx, PassPlan& p) {
    // One AO per run. The file parser already rejects both enabled; wherever HBAO stands in the file, it
    // wins.
    const bool hbaoEarlier = std::any_of(ctx.earlier.begin(), ctx.earlier.end(),
                                         [](const PassPlan& e) { return e.type == "HBAO" && e.runs; });
    const RendererPassDef* hbao = ctx.renderer.find("HBAO");
    if (hbaoEarlier || (hbao != nullptr && hbao->enabled && scaleRuns(*hbao))) {
        p.runs = false;
        p.reason = "HBAO runs: one ambient occlusion per run";
        return;
    }
    planAo(ctx, p, "HDAO.frag");
}

// The blur settings of reference §4.4, made safe for every parameter value.
struct BlurSettings {
    int radius = 2;
    float falloff = 0.0f;
    float sharpness = 0.0f;

    static BlurSettings from(const RendererPassDef& def) {
        BlurSettings b;
        const double r = std::clamp(passValue(def, "BlurRadius"), 0.0, 32.0);
        b.radius = static_cast<int>(std::floor(r));
        const double sigma = (r + 1.0) * 0.5;
        b.falloff = static_cast<float>(1.0 / (2.0 * sigma * sigma));
        // SceneScale 0 would make (x / 0)^2 infinite and the centre tap's 0 * Inf a NaN: capped instead.
        const double sharpness = passValue(def, "BlurSharpness");
        const double sceneScale = passValue(def, "SceneScale");
        const double s = sharpness == 0.0 ? 0.0 : sharpness / std::max(sceneScale, 1e-15);
        b.sharpness = static_cast<float>(std::min(s * s, 1e30));
        return b;
    }
};

// The framebuffer that writes RT0.a. The GBuffer's targets come with the frame, so it is made on first use
// (and again if the renderer ever hands over another RT0).
class Rt0Framebuffer {
public:
    void bind(const FrameState& f) {
        const GLuint rt0 = f.targets.rt(0);
        if (!fbo_ || texture_ != rt0) {
            fbo_ = gpu::createFramebuffer();
            glNamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, rt0, 0);
            texture_ = rt0;
        }
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
        glViewport(0, 0, f.targets.width(), f.targets.height());
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    }

private:
    gpu::FramebufferHandle fbo_;
    GLuint texture_ = 0;
};

// What HBAO and HDAO share: targets, the blur, the RT0.a write. Subclasses set their AO uniforms.
class ScreenSpaceAoPass : public DeferredPass {
public:
    ScreenSpaceAoPass(const gpu::Program& ao, const gpu::Program* blur, const AoShape& shape,
                      const BlurSettings& blurSettings, int width, int height)
        : ao_(ao), blur_(blur), shape_(shape), blurSettings_(blurSettings) {
        if (shape_.blur) {
            aoTarget_ = RenderTarget::create(shape_.width, shape_.height, kAoFormat, 0, true);
            intermediate_ = RenderTarget::create(width, height, kAoFormat, 0, true);
        }
    }

    void render(FrameState& f) override {
        glDisable(GL_BLEND);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_STENCIL_TEST);
        glDisable(GL_CULL_FACE);
        glUseProgram(ao_.get());
        bindTexture(ao_, "uRT1", 0, f.targets.rt(1));
        setUniform(ao_, "ppfx_RayScale", f.camera.rayScale);
        setUniform(ao_, "ppfx_RayOffset", f.camera.rayOffset);
        setUniform(ao_, "uTargetSize", glm::vec2(shape_.width, shape_.height));
        setAoUniforms(f, ao_);
        if (shape_.blur) {
            aoTarget_.bindForDrawing();
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            drawFullscreen(f);
            // Two separable passes: vertical into the full-size intermediate (this one also upsamples),
            // horizontal into RT0.a.
            useBlur(f, aoTarget_.texture.get(), {0, 1});
            intermediate_.bindForDrawing();
            drawFullscreen(f);
            useBlur(f, intermediate_.texture.get(), {1, 0});
            rt0_.bind(f);
            drawFullscreen(f);
        } else {
            rt0_.bind(f);
            drawFullscreen(f);
        }
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }

    [[nodiscard]] std::string summary() const override {
        char line[200];
        if (shape_.blur) {
            std::snprintf(line, sizeof line, "AO at %dx%d, bilateral blur radius %d into RT0.a", shape_.width,
                          shape_.height, blurSettings_.radius);
        } else {
            std::snprintf(line, sizeof line, "AO at %dx%d straight into RT0.a (NoBlur)", shape_.width,
                          shape_.height);
        }
        return line + details();
    }

protected:
    virtual void setAoUniforms(const FrameState& f, const gpu::Program& p) = 0;
    [[nodiscard]] virtual std::string details() const { return {}; }

private:
    // Binds the blur program reading `input` along `direction` (the caller binds the target and draws).
    void useBlur(const FrameState& f, GLuint input, glm::ivec2 direction) const {
        const gpu::Program& p = *blur_;
        glUseProgram(p.get());
        bindTexture(p, "uAO", 0, input);
        bindTexture(p, "uRT1", 1, f.targets.rt(1));
        if (GLint l = uniformLocation(p, "uDirection"); l >= 0) {
            glProgramUniform2i(p.get(), l, direction.x, direction.y);
        }
        setUniform(p, "uRadius", blurSettings_.radius);
        setUniform(p, "uFalloff", blurSettings_.falloff);
        setUniform(p, "uSharpness", blurSettings_.sharpness);
    }

    const gpu::Program& ao_;
    const gpu::Program* blur_;
    AoShape shape_;
    BlurSettings blurSettings_;
    RenderTarget aoTarget_;
    RenderTarget intermediate_;
    Rt0Framebuffer rt0_;
};

// A uniform in [0, 1) from the generator's exact 32-bit output (std::uniform_real_distribution's algorithm
// differs between standard libraries; this keeps the texture identical everywhere).
float unitRandom(std::mt19937& g) {
    return static_cast<float>(g() >> 8) * (1.0f / 16777216.0f);
}

// 64x64 (cos a, sin a, jitter, 0) with a = 2 pi rand / directions: a rotation within one direction's sector
// and the start offset along it. A fixed seed: the same AO pattern every frame and every run.
gpu::TextureHandle makeRandomTexture(int directions) {
    std::mt19937 g(0x48b40u);
    std::vector<float> texels(static_cast<std::size_t>(kRandomSize * kRandomSize * 4));
    for (std::size_t i = 0; i < texels.size(); i += 4) {
        const double a = 2.0 * kPi * unitRandom(g) / directions;
        texels[i + 0] = static_cast<float>(std::cos(a));
        texels[i + 1] = static_cast<float>(std::sin(a));
        texels[i + 2] = unitRandom(g);
        texels[i + 3] = 0.0f;
    }
    gpu::TextureHandle t = gpu::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(t.get(), 1, GL_RGBA32F, kRandomSize, kRandomSize);
    glTextureSubImage2D(t.get(), 0, 0, 0, kRandomSize, kRandomSize, GL_RGBA, GL_FLOAT, texels.data());
    glTextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(t.get(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    return t;
}

struct HbaoSettings {
    int steps = 8;
    int directions = 8;
    float radius = 0.25f;
    float attenuation = 1.0f;
    float angleBias = 0.0f; // radians
    float contrast = 1.0f;  // Contrast / (1 - sin(AngleBias))
    glm::vec2 randomUvScale{20.0f};

    static HbaoSettings from(const RendererPassDef& def) {
        HbaoSettings s;
        s.steps = static_cast<int>(std::clamp(passValue(def, "NumberOfSteps"), 0.0, 64.0));
        s.directions = static_cast<int>(std::clamp(passValue(def, "NumberOfDirections"), 1.0, 32.0));
        s.radius =
            static_cast<float>(std::max(passValue(def, "SceneScale") * passValue(def, "AORadius"), 0.0));
        s.attenuation = static_cast<float>(passValue(def, "Attenuation"));
        const double bias = std::clamp(passValue(def, "AngleBias"), 0.0, 89.0) * kPi / 180.0;
        s.angleBias = static_cast<float>(bias);
        s.contrast = static_cast<float>(passValue(def, "Contrast") / (1.0 - std::sin(bias)));
        s.randomUvScale = {passValue(def, "RandomUVScale", 0), passValue(def, "RandomUVScale", 1)};
        return s;
    }
};

class HbaoPass final : public ScreenSpaceAoPass {
public:
    HbaoPass(const gpu::Program& ao, const gpu::Program* blur, const AoShape& shape, const BlurSettings& b,
             int width, int height, const HbaoSettings& s)
        : ScreenSpaceAoPass(ao, blur, shape, b, width, height), s_(s),
          random_(makeRandomTexture(s.directions)) {}

protected:
    void setAoUniforms(const FrameState&, const gpu::Program& p) override {
        bindTexture(p, "uRandom", 1, random_.get());
        setUniform(p, "uRandomUVScale", s_.randomUvScale);
        setUniform(p, "uRadius", s_.radius);
        setUniform(p, "uRadius2", s_.radius * s_.radius);
        setUniform(p, "uAttenuation", s_.attenuation);
        setUniform(p, "uAngleBias", s_.angleBias);
        setUniform(p, "uContrast", s_.contrast);
        setUniform(p, "uNumSteps", s_.steps);
        setUniform(p, "uNumDirections", s_.directions);
    }
    [[nodiscard]] std::string details() const override {
        return ", " + std::to_string(s_.directions) + " directions x " + std::to_string(s_.steps) + " steps";
    }

private:
    HbaoSettings s_;
    gpu::TextureHandle random_;
};

struct HdaoSettings {
    int gathers = 20;
    float rejectRadius = 0.43f;
    float acceptRadius = 0.00312f;
    float normalScale = 0.3f;
    float acceptAngle = 0.98f;
    float contrast = 1.25f;

    static HdaoSettings from(const RendererPassDef& def) {
        // Gathers of the first 1, 2, 3, 4 rings of the pattern in HDAO.frag.
        constexpr std::array<int, 4> kRingGathers{2, 6, 12, 20};
        HdaoSettings s;
        const int rings = static_cast<int>(std::clamp(passValue(def, "NumberOfRings"), 1.0, 4.0));
        const int gathers = static_cast<int>(std::clamp(passValue(def, "NumberOfRingGathers"), 1.0, 20.0));
        s.gathers = std::min(gathers, kRingGathers[static_cast<std::size_t>(rings - 1)]);
        const double sceneScale = passValue(def, "SceneScale");
        s.rejectRadius = static_cast<float>(passValue(def, "AORejectRadius") * sceneScale);
        s.acceptRadius = static_cast<float>(passValue(def, "AOAcceptRadius") * sceneScale);
        s.normalScale = static_cast<float>(passValue(def, "NormalScale"));
        s.acceptAngle = static_cast<float>(passValue(def, "AcceptAngle"));
        s.contrast = static_cast<float>(passValue(def, "Contrast"));
        return s;
    }
};

class HdaoPass final : public ScreenSpaceAoPass {
public:
    HdaoPass(const gpu::Program& ao, const gpu::Program* blur, const AoShape& shape, const BlurSettings& b,
             int width, int height, const HdaoSettings& s)
        : ScreenSpaceAoPass(ao, blur, shape, b, width, height), s_(s) {}

protected:
    void setAoUniforms(const FrameState& f, const gpu::Program& p) override {
        // The pattern is laid out for 1024x768 and scales with the image; below that size it stays at one
        // texel per pattern unit, because a smaller scale would fetch the same texels several times and
        // shrink the kernel to a texel or two.
        const glm::vec2 scale{std::max(f.targets.width() / 1024.0f, 1.0f),
                              std::max(f.targets.height() / 768.0f, 1.0f)};
        setUniform(p, "uKernelScale", scale);
        setUniform(p, "uGathers", s_.gathers);
        setUniform(p, "uRejectRadius", s_.rejectRadius);
        setUniform(p, "uAcceptRadius", s_.acceptRadius);
        setUniform(p, "uNormalScale", s_.normalScale);
        setUniform(p, "uAcceptAngle", s_.acceptAngle);
        setUniform(p, "uContrast", s_.contrast);
    }
    [[nodiscard]] std::string details() const override {
        return ", " + std::to_string(s_.gathers) + " gathers";
    }

private:
    HdaoSettings s_;
};

struct Programs {
    const gpu::Program* ao = nullptr;
    const gpu::Program* blur = nullptr; // only with the blur
};

std::optional<Programs> compile(PassSetup& s, const std::string& fragment, const AoShape& shape) {
    Programs p;
    p.ao = s.shaders.get(kVertex, fragment, aoDefines(s.def), s.diags);
    if (shape.blur) {
        p.blur = s.shaders.get(kVertex, kBlurFragment, {}, s.diags);
    }
    if (p.ao == nullptr || (shape.blur && p.blur == nullptr)) {
        return std::nullopt;
    }
    return p;
}

std::unique_ptr<DeferredPass> createHbao(PassSetup& s) {
    const AoShape shape = shapeOf(s.def, s.plan.width, s.plan.height);
    const std::optional<Programs> p = compile(s, "deferred/HBAO.frag", shape);
    if (!p) {
        return nullptr;
    }
    return std::make_unique<HbaoPass>(*p->ao, p->blur, shape, BlurSettings::from(s.def), s.plan.width,
                                      s.plan.height, HbaoSettings::from(s.def));
}

std::unique_ptr<DeferredPass> createHdao(PassSetup& s) {
    const AoShape shape = shapeOf(s.def, s.plan.width, s.plan.height);
    const std::optional<Programs> p = compile(s, "deferred/HDAO.frag", shape);
    if (!p) {
        return nullptr;
    }
    return std::make_unique<HdaoPass>(*p->ao, p->blur, shape, BlurSettings::from(s.def), s.plan.width,
                                      s.plan.height, HdaoSettings::from(s.def));
}

} // namespace

void registerAoPasses(PassRegistry& r) {
    r.add({"HBAO", planHbao, createHbao});
    r.add({"HDAO", planHdao, createHdao});
}

} // namespace ppfx::deferred
