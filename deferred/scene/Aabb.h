// An axis-aligned box in world space. Starts empty (min > max), so extending it with the first point gives
// that point, and an empty scene stays recognisably empty instead of becoming a box around the origin.
#pragma once

#include <glm/glm.hpp>
#include <limits>

namespace ppfx::deferred {

struct Aabb {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{std::numeric_limits<float>::lowest()};

    [[nodiscard]] bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    [[nodiscard]] glm::vec3 centre() const { return (min + max) * 0.5f; }
    [[nodiscard]] glm::vec3 size() const { return max - min; }

    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Aabb& other) {
        if (!other.empty()) {
            extend(other.min);
            extend(other.max);
        }
    }
    // The box around this box's eight corners after the transform (what a world AABB of a mesh instance is).
    [[nodiscard]] Aabb transformed(const glm::mat4& m) const {
        Aabb out;
        if (empty()) {
            return out;
        }
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 corner{(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
            out.extend(glm::vec3(m * glm::vec4(corner, 1.0f)));
        }
        return out;
    }
};

} // namespace ppfx::deferred
