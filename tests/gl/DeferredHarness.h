// What the deferred GL tests share: scenes built in memory (exact geometry, no file in between), rendering
// them through a scene-renderer text, and reading targets back as float64 images.
#pragma once

#include "reference/RefImage.h"
#include "renderer/SceneRenderer.h"
#include "scene/Scene.h"

#include <memory>
#include <optional>
#include <string>

namespace ppfx::test {

// A quad in the plane through `centre` spanned by the half-axes u and v (normal u x v, counter-clockwise
// seen from the normal's side), with uv and tangents.
std::shared_ptr<deferred::MeshGeometry> quadGeometry(const glm::vec3& centre, const glm::vec3& u,
                                                     const glm::vec3& v);
// A UV sphere of radius r around the origin.
std::shared_ptr<deferred::MeshGeometry> sphereGeometry(float r, int rings, int segments);

deferred::MeshInstance instanceOf(std::shared_ptr<deferred::MeshGeometry> g, int material,
                                  const glm::mat4& world = glm::mat4(1.0f));

// A material with the given glTF inputs, the Blinn-Phong fields mapped as the loader maps them.
deferred::SceneMaterial pbrMaterial(const glm::vec3& base, float metallic, float roughness);

// An orthographic camera at `position` looking down -Z (world), half extents xmag = ymag.
deferred::SceneCamera orthoCameraDown(const glm::vec3& position, float mag, float znear, float zfar);

struct DeferredRun {
    std::unique_ptr<deferred::SceneRenderer> renderer;
    reference::RefImage image; // the final image, bottom-up RGBA
    deferred::CameraState camera;
    std::string diagnostics;
};

// Renders `frames` frames of scene at w x h with the scene-renderer text (a <SceneRenderer> document) and
// reads the final image back. The test fails (and nullopt returns) on any error.
// aovs: GBuffer views whose targets must be allocated even when no pass reads them (for readGBuffer).
std::optional<DeferredRun> renderScene(const deferred::Scene& scene, const std::string& srText, int w, int h,
                                       const deferred::SceneCamera& camera, int frames = 1, double fps = 25.0,
                                       const std::vector<std::string>& aovs = {});

// A GBuffer target of the last frame, bottom-up RGBA.
reference::RefImage readGBuffer(const deferred::SceneRenderer& r, int target);

// "<SceneRenderer Version="1"><General GBuffer=precision/>" + passes + "</SceneRenderer>".
std::string srText(const std::string& passes, const std::string& precision = "FP32");

} // namespace ppfx::test
