#include "renderer/SceneRenderer.h"

#include "gpu/EnvironmentCube.h"
#include "gpu/Uniforms.h"
#include "hdr/EndHdrStage.h"

#include <chrono>

namespace ppfx::deferred {

SceneRenderer::SceneRenderer(const Scene& scene, std::unique_ptr<RendererDef> def,
                             const format::SearchPaths& paths, bool gammaCorrection)
    : scene_(scene), def_(std::move(def)), shaders_(paths), gpu_(scene, gammaCorrection) {}

SceneRenderer::~SceneRenderer() = default;

std::unique_ptr<SceneRenderer> SceneRenderer::create(const Scene& scene, RendererDef renderer,
                                                     const RenderRequest& request,
                                                     const format::SearchPaths& paths,
                                                     const PassRegistry& passes, bool captureHdr,
                                                     Diagnostics& diags) {
    auto def = std::make_unique<RendererDef>(std::move(renderer));
    const RendererPassDef* gbuffer = def->find("GBuffer");
    const bool gamma = gbuffer == nullptr || !gbuffer->hasFlag("NoGammaCorrection");
    std::unique_ptr<SceneRenderer> r(new SceneRenderer(scene, std::move(def), paths, gamma));
    r->plan_ = planRender(scene, *r->def_, request, passes);
    const RenderPlan& p = r->plan_;
    r->targets_ = std::make_unique<FrameTargets>(p.width, p.height, p.precision, p.gbufferTargets);
    r->emptyVao_ = gpu::createVertexArray();
    r->captureHdr_ = captureHdr;
    bool ok = true;
    for (const PassPlan& pp : p.passes) {
        if (!pp.runs) {
            continue;
        }
        PassSetup setup{scene, p, pp, *pp.def, r->shaders_, diags};
        std::unique_ptr<DeferredPass> pass = passes.find(pp.type)->create(setup);
        if (!pass) {
            ok = false;
            continue; // keep going: every broken variant is reported at once
        }
        r->passes_.emplace_back(pp.type, std::move(pass));
        if (pp.type == "EndHDR") {
            const EndHdrSettings s = EndHdrSettings::fromPass(*pp.def);
            r->displayEncoded_ = s.gammaCorrection && s.gamma > 0.0;
        }
    }
    if (scene.environment()) {
        r->background_ = r->shaders_.get("deferred/screen.vert", "deferred/Background.frag", {}, diags);
        gpu::TextureHandle cube =
            makeEnvironmentCube(r->gpu_.environmentLatLong(), scene.environment()->width, r->shaders_, diags);
        ok = ok && r->background_ != nullptr && cube;
        r->gpu_.setEnvironmentCube(std::move(cube));
    }
    if (!ok) {
        return nullptr;
    }
    if (captureHdr) {
        r->hdrCapture_ = RenderTarget::create(p.width, p.height, r->targets_->colourFormat());
    }
    for (std::size_t i = 0; i < r->passes_.size(); ++i) {
        r->queries_.push_back(gpu::createQuery(GL_TIME_ELAPSED));
    }
    return r;
}

void SceneRenderer::renderFrame(const CameraState& camera, const runtime::FrameTime& time) {
    FrameTargets& t = *targets_;
    t.resetSwap();
    // The original's SRPBegin: the image starts black and transparent; the environment, if any, is the
    // background the GBuffer's stencil leaves alone.
    t.current().bindForDrawing();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    FrameState frame{scene_, gpu_, camera, t, time, emptyVao_.get(), firstFrame_};
    timings_.clear();
    std::vector<double> wall(passes_.size(), 0.0);
    bool captured = false;
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        auto& [type, pass] = passes_[i];
        if (type == "EndHDR" && hdrCapture_) {
            glCopyImageSubData(t.current().texture.get(), GL_TEXTURE_2D, 0, 0, 0, 0,
                               hdrCapture_->texture.get(), GL_TEXTURE_2D, 0, 0, 0, 0, t.width(), t.height(),
                               1);
            captured = true;
        }
        if (profiling_) {
            glFinish();
        }
        const auto start = std::chrono::steady_clock::now();
        glBeginQuery(GL_TIME_ELAPSED, queries_[i].get());
        pass->render(frame);
        if (type == "GBuffer" && background_ != nullptr) {
            drawBackground(camera);
        }
        glEndQuery(GL_TIME_ELAPSED);
        if (profiling_) {
            glFinish();
            wall[i] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        }
    }
    if (hdrCapture_ && !captured) {
        glCopyImageSubData(t.current().texture.get(), GL_TEXTURE_2D, 0, 0, 0, 0, hdrCapture_->texture.get(),
                           GL_TEXTURE_2D, 0, 0, 0, 0, t.width(), t.height(), 1);
    }
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(queries_[i].get(), GL_QUERY_RESULT, &ns);
        timings_.push_back({passes_[i].first, static_cast<double>(ns) * 1e-6, wall[i]});
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    firstFrame_ = false;
}

void SceneRenderer::drawBackground(const CameraState& camera) {
    const gpu::Program& p = *background_;
    targets_->current().bindForDrawing();
    glDisable(GL_BLEND);
    glUseProgram(p.get());
    bindTexture(p, "uRT1", 0, targets_->rt(1));
    bindTexture(p, "uEnvironment", 1, gpu_.environmentLatLong());
    setUniform(p, "uInverseView", camera.inverseView);
    setUniform(p, "uOrthographic", camera.orthographic ? 1 : 0);
    setUniform(p, "ppfx_RayScale", camera.rayScale);
    glBindVertexArray(emptyVao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

const RenderTarget& SceneRenderer::image() const {
    return targets_->current();
}

const RenderTarget* SceneRenderer::hdrImage() const {
    return hdrCapture_ ? &*hdrCapture_ : nullptr;
}

std::vector<std::pair<std::string, std::string>> SceneRenderer::summaries() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [type, pass] : passes_) {
        std::string s = pass->summary();
        if (!s.empty()) {
            out.emplace_back(type, std::move(s));
        }
    }
    return out;
}

std::optional<SceneCamera> chooseCamera(const Scene& scene, int index, float aspect, Diagnostics& diags) {
    if (index < 0) {
        if (!scene.cameras().empty()) {
            return scene.cameras().front();
        }
        return scene.defaultCamera(aspect);
    }
    if (index >= static_cast<int>(scene.cameras().size())) {
        diags.error("PPD030", SourceLocation{scene.source(), 0, 0},
                    "camera " + std::to_string(index) + " does not exist: the scene has " +
                        std::to_string(scene.cameras().size()) + " camera(s), numbered from 0");
        return std::nullopt;
    }
    return scene.cameras()[static_cast<std::size_t>(index)];
}

} // namespace ppfx::deferred
