// One triangle mesh as plain arrays, the form the shape helpers produce and GltfWriter stores: what a glTF
// primitive holds, before any accessor or buffer exists.
#pragma once

#include <cstdint>
#include <vector>

namespace ppfx::deferred::testscenes {

struct MeshData {
    std::vector<float> positions;       // xyz per vertex
    std::vector<float> normals;         // xyz per vertex, unit
    std::vector<float> uv0;             // uv per vertex, or empty
    std::vector<float> tangents;        // xyzw per vertex (w: glTF's bitangent sign), or empty
    std::vector<std::uint32_t> indices; // triangle list, counter-clockwise seen from the normal's side

    [[nodiscard]] std::size_t vertexCount() const { return positions.size() / 3; }
    [[nodiscard]] std::size_t triangleCount() const { return indices.size() / 3; }

    // Appends other's vertices and triangles (its indices shifted), so several patches make one mesh.
    void append(const MeshData& other);
};

} // namespace ppfx::deferred::testscenes
