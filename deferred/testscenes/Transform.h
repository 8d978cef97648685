// A node's placement as glTF stores it (translation, rotation, scale), with the constructors scenes need:
// cameras and lights look down their local -Z, so placing one means turning -Z toward a target.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace ppfx::deferred::testscenes {

struct Transform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; // w, x, y, z (glm's order; glTF stores x, y, z, w)
    glm::vec3 scale{1.0f};

    // T * R * S, glTF's order.
    [[nodiscard]] glm::mat4 matrix() const;
    // Where the node's -Z points in world space (a camera's view direction, a light's direction).
    [[nodiscard]] glm::vec3 forward() const;
    // Where the node's +Y points in world space (a camera's up).
    [[nodiscard]] glm::vec3 up() const;

    static Transform at(const glm::vec3& translation);
    // Local -Z toward direction, local +Y as close to up as the direction allows; when the direction is
    // (anti)parallel to up, -Z of the world serves as up instead, so a light pointing straight down works.
    static Transform aimed(const glm::vec3& position, const glm::vec3& direction,
                           const glm::vec3& up = {0.0f, 1.0f, 0.0f});
    static Transform lookAt(const glm::vec3& eye, const glm::vec3& target,
                            const glm::vec3& up = {0.0f, 1.0f, 0.0f});
};

} // namespace ppfx::deferred::testscenes
