#include "gpu/CameraState.h"

#include <algorithm>
#include <cmath>

namespace ppfx::deferred {

CameraState CameraState::from(const SceneCamera& camera, const Scene& scene, float aspect) {
    CameraState s;
    s.view = camera.view();
    s.inverseView = camera.world;
    s.projection = camera.projection(aspect);
    const float a = camera.aspect > 0.0f ? camera.aspect : aspect;
    s.zNear = camera.znear;
    if (camera.type == ProjectionType::Perspective) {
        const float t = std::tan(camera.yfov * 0.5f);
        s.rayScale = {t * a, t};
    } else {
        s.orthographic = true;
        s.rayOffset = {camera.xmag, camera.ymag};
    }
    if (camera.zfar > 0.0f) {
        s.zFar = camera.zfar;
    } else {
        const Aabb& b = scene.bounds();
        float far = 1.0f;
        if (!b.empty()) {
            const glm::vec3 centre = (b.min + b.max) * 0.5f;
            const float radius = glm::length(b.max - b.min) * 0.5f;
            const glm::vec3 c = glm::vec3(s.view * glm::vec4(centre, 1.0f));
            far = std::max(-c.z + radius, s.zNear * 2.0f);
        }
        s.zFar = far;
    }
    return s;
}

} // namespace ppfx::deferred
