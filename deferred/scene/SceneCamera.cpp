#include "scene/SceneCamera.h"

#include <glm/gtc/matrix_transform.hpp>

namespace ppfx::deferred {

glm::mat4 SceneCamera::view() const {
    return glm::inverse(world);
}

glm::mat4 SceneCamera::projection(float viewportAspect) const {
    if (type == ProjectionType::Orthographic) {
        return glm::ortho(-xmag, xmag, -ymag, ymag, znear, zfar);
    }
    const float a = aspect > 0.0f ? aspect : viewportAspect;
    if (zfar <= 0.0f) {
        return glm::infinitePerspective(yfov, a, znear);
    }
    return glm::perspective(yfov, a, znear, zfar);
}

} // namespace ppfx::deferred
