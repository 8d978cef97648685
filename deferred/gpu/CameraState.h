// The camera as the image-space passes need it. View-space positions are rebuilt from the GBuffer's linear
// depth z (RT1.b, positive in front of the camera) and the pixel's normalized position uv in [0,1]^2:
//   P = vec3((2 uv - 1) * (rayScale * z + rayOffset), -z)
// which covers both projections: perspective has rayScale = (tan(fovy/2) * aspect, tan(fovy/2)) and offset 0,
// orthographic has scale 0 and offset (xmag, ymag).
#pragma once

#include "scene/Scene.h"

#include <glm/glm.hpp>

namespace ppfx::deferred {

struct CameraState {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 inverseView{1.0f};
    glm::vec2 rayScale{0.0f};
    glm::vec2 rayOffset{0.0f};
    float zNear = 0.1f;
    // The far distance fog and DOF normalise by: the camera's zfar, or, for an infinite projection, the far
    // side of the scene's bounding sphere (so fog still reaches full density on the farthest geometry).
    float zFar = 100.0f;
    bool orthographic = false;

    static CameraState from(const SceneCamera& camera, const Scene& scene, float aspect);
};

} // namespace ppfx::deferred
