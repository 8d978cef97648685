#include "testscenes/Shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ppfx::deferred::testscenes {

namespace {

void pushVec(std::vector<float>& v, const glm::vec3& p) {
    v.insert(v.end(), {p.x, p.y, p.z});
}

// Quads of a (rows + 1) x (columns + 1) vertex grid, row 0 at the top of the texture: a is the top left
// corner of a cell, so (a, c, d) and (a, d, b) turn counter-clockwise seen from the front.
void gridIndices(MeshData& m, int rows, int columns, std::uint32_t base, bool skipTopFan,
                 bool skipBottomFan) {
    const auto stride = static_cast<std::uint32_t>(columns + 1);
    for (int i = 0; i < rows; ++i) {
        for (int j = 0; j < columns; ++j) {
            const std::uint32_t a =
                base + static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(j);
            const std::uint32_t b = a + 1;
            const std::uint32_t c = a + stride;
            const std::uint32_t d = c + 1;
            // At a sphere's poles one triangle of each cell has two corners on the pole and no area.
            if (!(skipBottomFan && i == rows - 1)) {
                m.indices.insert(m.indices.end(), {a, c, d});
            }
            if (!(skipTopFan && i == 0)) {
                m.indices.insert(m.indices.end(), {a, d, b});
            }
        }
    }
}

struct FaceFrame {
    glm::vec3 normal;
    glm::vec3 right;
    glm::vec3 up;
};

// Outward frames with cross(right, up) = normal; walls keep +Y up so their textures stand upright.
FaceFrame outwardFrame(BoxFace face) {
    switch (face) {
    case BoxFace::PosX:
        return {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
    case BoxFace::NegX:
        return {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}};
    case BoxFace::PosY:
        return {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}};
    case BoxFace::NegY:
        return {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
    case BoxFace::PosZ:
        return {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
    case BoxFace::NegZ:
        return {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}};
    }
    return {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
}

} // namespace

MeshData makePatch(const glm::vec3& centre, const glm::vec3& right, const glm::vec3& up, int subdivisions,
                   const glm::vec2& uvRepeat) {
    const int n = std::max(1, subdivisions);
    const glm::vec3 normal = glm::normalize(glm::cross(right, up));
    const glm::vec3 tangent = glm::normalize(right);
    MeshData m;
    for (int i = 0; i <= n; ++i) {
        const float t = static_cast<float>(i) / static_cast<float>(n);
        for (int j = 0; j <= n; ++j) {
            const float s = static_cast<float>(j) / static_cast<float>(n);
            pushVec(m.positions, centre + (s - 0.5f) * right + (0.5f - t) * up);
            pushVec(m.normals, normal);
            m.uv0.insert(m.uv0.end(), {s * uvRepeat.x, t * uvRepeat.y});
            m.tangents.insert(m.tangents.end(), {tangent.x, tangent.y, tangent.z, 1.0f});
        }
    }
    gridIndices(m, n, n, 0, false, false);
    return m;
}

MeshData makeQuad(const glm::vec2& size, int subdivisions, const glm::vec2& uvRepeat) {
    return makePatch(glm::vec3(0.0f), {size.x, 0.0f, 0.0f}, {0.0f, size.y, 0.0f}, subdivisions, uvRepeat);
}

MeshData makeFloor(const glm::vec2& size, int subdivisions, const glm::vec2& uvRepeat) {
    // up = -Z: the texture's top lies away from a viewer on +Z looking down -Z, as a picture on the ground.
    return makePatch(glm::vec3(0.0f), {size.x, 0.0f, 0.0f}, {0.0f, 0.0f, -size.y}, subdivisions, uvRepeat);
}

MeshData makeBoxFace(const glm::vec3& size, BoxFace face, Facing facing, int subdivisions,
                     const glm::vec2& uvRepeat) {
    const FaceFrame f = outwardFrame(face);
    const glm::vec3 half = 0.5f * size;
    const glm::vec3 centre = f.normal * half;
    // Full extents: the frame's axes are unit axes, so a component-wise product picks the box's length.
    const glm::vec3 right = f.right * size;
    const glm::vec3 up = f.up * size;
    // Seen from inside, mirroring right keeps the texture readable and the triangles facing the viewer.
    return makePatch(centre, facing == Facing::Outward ? right : -right, up, subdivisions, uvRepeat);
}

MeshData makeBox(const glm::vec3& size, Facing facing, int subdivisions) {
    MeshData m;
    for (BoxFace face :
         {BoxFace::PosX, BoxFace::NegX, BoxFace::PosY, BoxFace::NegY, BoxFace::PosZ, BoxFace::NegZ}) {
        m.append(makeBoxFace(size, face, facing, subdivisions));
    }
    return m;
}

MeshData makeUvSphere(float radius, int rings, int segments) {
    const int nr = std::max(2, rings);
    const int ns = std::max(3, segments);
    constexpr float pi = std::numbers::pi_v<float>;
    MeshData m;
    for (int i = 0; i <= nr; ++i) {
        const float v = static_cast<float>(i) / static_cast<float>(nr);
        const float theta = v * pi;
        // Exact poles, so the fans meet in one point and the normals there are exactly +-Y.
        const float sinTheta = (i == 0 || i == nr) ? 0.0f : std::sin(theta);
        const float cosTheta = i == 0 ? 1.0f : (i == nr ? -1.0f : std::cos(theta));
        for (int j = 0; j <= ns; ++j) {
            const float u = static_cast<float>(j) / static_cast<float>(ns);
            const float phi = u * 2.0f * pi;
            const glm::vec3 n(sinTheta * std::sin(phi), cosTheta, sinTheta * std::cos(phi));
            pushVec(m.positions, radius * n);
            pushVec(m.normals, n);
            m.uv0.insert(m.uv0.end(), {u, v});
            // d(position)/du, which stays defined at the poles.
            m.tangents.insert(m.tangents.end(), {std::cos(phi), 0.0f, -std::sin(phi), 1.0f});
        }
    }
    gridIndices(m, nr, ns, 0, true, true);
    return m;
}

} // namespace ppfx::deferred::testscenes
