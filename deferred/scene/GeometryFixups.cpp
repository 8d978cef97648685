#include "scene/GeometryFixups.h"

#include <cmath>

namespace ppfx::deferred {

namespace {

glm::vec3 vec3At(const std::vector<float>& v, std::size_t i) {
    return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}
glm::vec2 vec2At(const std::vector<float>& v, std::size_t i) {
    return {v[2 * i], v[2 * i + 1]};
}

template <int N>
std::vector<float> perCorner(const std::vector<float>& v, const std::vector<std::uint32_t>& indices) {
    std::vector<float> out;
    if (v.empty()) {
        return out;
    }
    out.reserve(indices.size() * N);
    for (std::uint32_t i : indices) {
        for (int c = 0; c < N; ++c) {
            out.push_back(v[static_cast<std::size_t>(i) * N + c]);
        }
    }
    return out;
}

} // namespace

void makeFlatNormals(MeshGeometry& g) {
    g.positions = perCorner<3>(g.positions, g.indices);
    g.tangents = perCorner<4>(g.tangents, g.indices);
    g.uv0 = perCorner<2>(g.uv0, g.indices);
    g.normals.assign(g.positions.size(), 0.0f);
    for (std::size_t t = 0; t < g.indices.size() / 3; ++t) {
        const glm::vec3 a = vec3At(g.positions, 3 * t);
        const glm::vec3 b = vec3At(g.positions, 3 * t + 1);
        const glm::vec3 c = vec3At(g.positions, 3 * t + 2);
        glm::vec3 n = glm::cross(b - a, c - a);
        const float len = glm::length(n);
        // A degenerate triangle covers no pixel; any unit normal keeps the GBuffer finite.
        n = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
        for (std::size_t k = 0; k < 3; ++k) {
            for (int c2 = 0; c2 < 3; ++c2) {
                g.normals[(3 * t + k) * 3 + c2] = n[c2];
            }
        }
    }
    for (std::size_t i = 0; i < g.indices.size(); ++i) {
        g.indices[i] = static_cast<std::uint32_t>(i);
    }
}

void computeTangents(MeshGeometry& g) {
    const std::size_t n = g.vertexCount();
    if (g.normals.size() != 3 * n || g.uv0.size() != 2 * n) {
        return;
    }
    std::vector<glm::vec3> tan(n, glm::vec3(0.0f));
    std::vector<glm::vec3> bitan(n, glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < g.indices.size(); t += 3) {
        const std::uint32_t i0 = g.indices[t];
        const std::uint32_t i1 = g.indices[t + 1];
        const std::uint32_t i2 = g.indices[t + 2];
        const glm::vec3 e1 = vec3At(g.positions, i1) - vec3At(g.positions, i0);
        const glm::vec3 e2 = vec3At(g.positions, i2) - vec3At(g.positions, i0);
        const glm::vec2 d1 = vec2At(g.uv0, i1) - vec2At(g.uv0, i0);
        const glm::vec2 d2 = vec2At(g.uv0, i2) - vec2At(g.uv0, i0);
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-20f) {
            continue; // no UV area: this triangle says nothing about the tangent frame
        }
        const float r = 1.0f / det;
        const glm::vec3 s = (e1 * d2.y - e2 * d1.y) * r;
        const glm::vec3 u = (e2 * d1.x - e1 * d2.x) * r;
        for (std::uint32_t i : {i0, i1, i2}) {
            tan[i] += s;
            bitan[i] += u;
        }
    }
    g.tangents.assign(4 * n, 0.0f);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 nrm = vec3At(g.normals, i);
        glm::vec3 t = tan[i] - nrm * glm::dot(nrm, tan[i]);
        float len = glm::length(t);
        if (len < 1e-12f) {
            // Any vector orthogonal to the normal keeps the frame valid where UVs are degenerate.
            t = std::abs(nrm.x) < 0.9f ? glm::cross(nrm, glm::vec3(1, 0, 0))
                                       : glm::cross(nrm, glm::vec3(0, 1, 0));
            len = glm::length(t);
        }
        t /= len;
        // glTF's v runs down the image while a normal map's +Y points up it, so the bitangent
        // cross(n, t) * w must follow decreasing v: the opposite of dP/dv.
        const float w = glm::dot(glm::cross(nrm, t), bitan[i]) > 0.0f ? -1.0f : 1.0f;
        g.tangents[4 * i] = t.x;
        g.tangents[4 * i + 1] = t.y;
        g.tangents[4 * i + 2] = t.z;
        g.tangents[4 * i + 3] = w;
    }
}

} // namespace ppfx::deferred
