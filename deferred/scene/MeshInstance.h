// Geometry of one glTF primitive and its placements. A primitive's vertex data is converted once into plain
// float arrays and shared by every node that instances its mesh, so a forest of one tree costs one tree.
#pragma once

#include "scene/Aabb.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

namespace ppfx::deferred {

struct MeshGeometry {
    std::vector<float> positions; // xyz per vertex
    std::vector<float> normals;   // xyz per vertex, unit (flat normals computed when the file has none)
    std::vector<float> tangents;  // xyzw per vertex (w = bitangent sign); empty when neither given nor needed
    std::vector<float> uv0;       // uv per vertex (TEXCOORD_0), empty when absent
    std::vector<std::uint32_t> indices; // triangle list (strips and fans converted)
    Aabb bounds;                        // object space

    [[nodiscard]] std::size_t vertexCount() const { return positions.size() / 3; }
    [[nodiscard]] std::size_t triangleCount() const { return indices.size() / 3; }
};

struct MeshInstance {
    std::string name; // "node name/mesh name" or the JSON path, for messages and the viewer
    std::shared_ptr<const MeshGeometry> geometry;
    int material = 0; // index into Scene::materials(); primitives without one get the glTF default material
    glm::mat4 world{1.0f};
    Aabb bounds;   // world space
    int mesh = -1; // glTF indices, for tools that map back to the file
    int primitive = -1;
    int node = -1;
};

} // namespace ppfx::deferred
