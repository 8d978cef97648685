// A glTF scene as the viewer's input: the deferred renderer draws it every frame with an orbit camera (which
// starts as `ppfx render` would place it), and the result is the image the chains work on. Pass toggles and
// the GBuffer debug view rebuild the renderer from an edited copy of its scene-renderer definition.
#pragma once

#include "renderer/SceneRenderer.h"
#include "scene/Scene.h"

#include <memory>
#include <optional>
#include <string>

namespace ppfx::viewer {

struct OrbitCamera {
    glm::vec3 target{0.0f};
    float distance = 1.0f;
    float yaw = 0.0f;   // radians around +Y
    float pitch = 0.0f; // radians above the horizon
    bool moved = false; // false: the scene's own (or the default) camera is used as is

    // The camera looking at target from the orbit position, with the projection of `base`.
    [[nodiscard]] deferred::SceneCamera camera(const deferred::SceneCamera& base) const;
    static OrbitCamera around(const deferred::SceneCamera& c, const deferred::Scene& scene);
};

class SceneSource {
public:
    // Loads the scene and the scene-renderer file (empty: the built-in one). Errors go to diags.
    static std::unique_ptr<SceneSource> load(const std::string& scenePath, const std::string& srPath,
                                             int width, int height, const format::SearchPaths& paths,
                                             Diagnostics& diags);

    // Renders frame `time` and returns the texture (width x height).
    GLuint render(const runtime::FrameTime& time);
    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    [[nodiscard]] bool displayEncoded() const { return renderer_->displayEncoded(); }

    // What the viewer's panel edits; apply() rebuilds the renderer.
    [[nodiscard]] deferred::RendererDef& definition() { return def_; }
    bool apply(Diagnostics& diags);
    // "" = none, else a GBuffer view name shown by GBufferDebug.
    void setDebugView(const std::string& view) { debugView_ = view; }
    [[nodiscard]] const std::string& debugView() const { return debugView_; }
    [[nodiscard]] OrbitCamera& orbit() { return orbit_; }
    [[nodiscard]] const deferred::SceneRenderer& renderer() const { return *renderer_; }
    [[nodiscard]] const deferred::SceneCamera& baseCamera() const { return base_; }

private:
    deferred::Scene scene_{deferred::Scene::Parts{}};
    deferred::RendererDef def_;
    std::string debugView_;
    format::SearchPaths paths_;
    int width_ = 0;
    int height_ = 0;
    deferred::SceneCamera base_;
    OrbitCamera orbit_;
    std::unique_ptr<deferred::SceneRenderer> renderer_;
};

} // namespace ppfx::viewer
