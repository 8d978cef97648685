// A camera of a scene: glTF's perspective or orthographic projection and the camera node's world transform.
// Like glTF, the camera looks down its local -Z with +Y up.
#pragma once

#include <glm/glm.hpp>
#include <string>

namespace ppfx::deferred {

enum class ProjectionType { Perspective, Orthographic };

struct SceneCamera {
    std::string name;
    ProjectionType type = ProjectionType::Perspective;
    float yfov = 0.785398f; // radians, perspective
    float aspect = 0.0f;    // width / height; 0 = the viewport's (glTF's aspectRatio is optional)
    float znear = 0.1f;
    float zfar = 0.0f;     // 0 = infinite (perspective only)
    float xmag = 1.0f;     // half width, orthographic
    float ymag = 1.0f;     // half height, orthographic
    glm::mat4 world{1.0f}; // camera to world

    [[nodiscard]] glm::mat4 view() const;
    // OpenGL clip space (z in [-1, 1]). viewportAspect is used when the camera has no aspect of its own.
    [[nodiscard]] glm::mat4 projection(float viewportAspect) const;
    [[nodiscard]] glm::vec3 position() const { return glm::vec3(world[3]); }
};

} // namespace ppfx::deferred
