#include "testscenes/Transform.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace ppfx::deferred::testscenes {

glm::mat4 Transform::matrix() const {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translation);
    m *= glm::mat4_cast(rotation);
    return glm::scale(m, scale);
}

glm::vec3 Transform::forward() const {
    return glm::normalize(rotation * glm::vec3(0.0f, 0.0f, -1.0f));
}

glm::vec3 Transform::up() const {
    return glm::normalize(rotation * glm::vec3(0.0f, 1.0f, 0.0f));
}

Transform Transform::at(const glm::vec3& translation) {
    Transform t;
    t.translation = translation;
    return t;
}

Transform Transform::aimed(const glm::vec3& position, const glm::vec3& direction, const glm::vec3& up) {
    const glm::vec3 f = glm::normalize(direction);
    glm::vec3 u = glm::normalize(up);
    if (std::abs(glm::dot(f, u)) > 0.9999f) {
        u = glm::vec3(0.0f, 0.0f, -1.0f);
        if (std::abs(glm::dot(f, u)) > 0.9999f) {
            u = glm::vec3(0.0f, 1.0f, 0.0f);
        }
    }
    const glm::vec3 right = glm::normalize(glm::cross(f, u));
    const glm::vec3 trueUp = glm::cross(right, f);
    Transform t = at(position);
    t.rotation = glm::normalize(glm::quat_cast(glm::mat3(right, trueUp, -f)));
    return t;
}

Transform Transform::lookAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
    return aimed(eye, target - eye, up);
}

} // namespace ppfx::deferred::testscenes
