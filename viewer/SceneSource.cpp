#include "viewer/SceneSource.h"

#include "scene/SceneLoader.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace ppfx::viewer {

deferred::SceneCamera OrbitCamera::camera(const deferred::SceneCamera& base) const {
    if (!moved) {
        return base;
    }
    deferred::SceneCamera c = base;
    const glm::vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    c.world = glm::inverse(glm::lookAt(target + dir * distance, target, glm::vec3(0.0f, 1.0f, 0.0f)));
    return c;
}

OrbitCamera OrbitCamera::around(const deferred::SceneCamera& c, const deferred::Scene& scene) {
    OrbitCamera o;
    o.target = scene.bounds().empty() ? glm::vec3(0.0f) : scene.bounds().centre();
    const glm::vec3 pos = c.position();
    const glm::vec3 d = pos - o.target;
    o.distance = std::max(glm::length(d), 1e-3f);
    const glm::vec3 n = d / o.distance;
    o.pitch = std::asin(std::clamp(n.y, -1.0f, 1.0f));
    o.yaw = std::atan2(n.x, n.z);
    return o;
}

std::unique_ptr<SceneSource> SceneSource::load(const std::string& scenePath, const std::string& srPath,
                                               int width, int height, const format::SearchPaths& paths,
                                               Diagnostics& diags) {
    auto s = std::make_unique<SceneSource>();
    std::optional<deferred::RendererDef> def =
        srPath.empty() ? std::optional<deferred::RendererDef>(deferred::defaultRenderer())
                       : deferred::parseRendererFile(srPath, paths, diags);
    if (!def) {
        return nullptr;
    }
    deferred::SceneLoadOptions lo;
    lo.environmentPath = def->environmentMap;
    std::optional<deferred::Scene> scene = deferred::loadScene(scenePath, diags, lo);
    if (!scene) {
        return nullptr;
    }
    s->scene_ = std::move(*scene);
    s->def_ = std::move(*def);
    s->paths_ = paths;
    s->width_ = width;
    s->height_ = height;
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    std::optional<deferred::SceneCamera> cam = deferred::chooseCamera(s->scene_, -1, aspect, diags);
    if (!cam) {
        return nullptr;
    }
    s->base_ = *cam;
    s->orbit_ = OrbitCamera::around(*cam, s->scene_);
    if (!s->apply(diags)) {
        return nullptr;
    }
    return s;
}

bool SceneSource::apply(Diagnostics& diags) {
    deferred::RendererDef def = def_;
    for (deferred::RendererPassDef& p : def.passes) {
        if (p.type->name == "GBufferDebug") {
            p.enabled = !debugView_.empty();
            if (!debugView_.empty()) {
                p.choices["View"] = debugView_;
            }
        }
    }
    deferred::RenderRequest request;
    request.width = width_;
    request.height = height_;
    std::unique_ptr<deferred::SceneRenderer> r = deferred::SceneRenderer::create(
        scene_, std::move(def), request, paths_, deferred::builtinPasses(), false, diags);
    if (!r) {
        return false;
    }
    renderer_ = std::move(r);
    return true;
}

GLuint SceneSource::render(const runtime::FrameTime& time) {
    const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
    renderer_->renderFrame(deferred::CameraState::from(orbit_.camera(base_), scene_, aspect), time);
    return renderer_->image().texture.get();
}

} // namespace ppfx::viewer
