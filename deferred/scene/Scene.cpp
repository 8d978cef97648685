#include "scene/Scene.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace ppfx::deferred {

Scene::Scene(Parts parts) : parts_(std::move(parts)) {
    for (const MeshInstance& instance : parts_.instances) {
        bounds_.extend(instance.bounds);
    }
}

SceneCamera Scene::defaultCamera(float aspect) const {
    Aabb box = bounds_;
    if (box.empty()) {
        box.extend(glm::vec3(-0.5f));
        box.extend(glm::vec3(0.5f));
    }
    const glm::vec3 centre = box.centre();
    // A flat or point-like scene still needs a positive radius for the planes.
    const float radius = std::max(0.5f * glm::length(box.size()), 1e-3f);

    SceneCamera camera;
    camera.name = "default";
    camera.type = ProjectionType::Perspective;
    camera.yfov = glm::radians(45.0f);
    camera.aspect = aspect > 0.0f ? aspect : 1.0f;
    const float halfY = 0.5f * camera.yfov;
    const float halfX = std::atan(std::tan(halfY) * camera.aspect);
    const float halfAngle = std::min(halfY, halfX);
    const float distance = radius / std::sin(halfAngle);
    // Margins of a few percent keep the sphere's extreme points off the clip planes, where depth precision
    // and rounding would cut them.
    camera.znear = std::max((distance - radius) * 0.9f, radius * 1e-3f);
    camera.zfar = (distance + radius) * 1.1f;
    // A three-quarter view from above (30 degrees up, 30 degrees to the right of +Z): a ground plane or a
    // flat layout seen straight from +Z would be edge-on and invisible.
    const glm::vec3 eye = centre + kDefaultViewDirection * distance;
    camera.world = glm::inverse(glm::lookAt(eye, centre, glm::vec3(0.0f, 1.0f, 0.0f)));
    return camera;
}

} // namespace ppfx::deferred
