#include "testscenes/MeshData.h"

namespace ppfx::deferred::testscenes {

void MeshData::append(const MeshData& other) {
    const auto base = static_cast<std::uint32_t>(vertexCount());
    positions.insert(positions.end(), other.positions.begin(), other.positions.end());
    normals.insert(normals.end(), other.normals.begin(), other.normals.end());
    uv0.insert(uv0.end(), other.uv0.begin(), other.uv0.end());
    tangents.insert(tangents.end(), other.tangents.begin(), other.tangents.end());
    for (std::uint32_t i : other.indices) {
        indices.push_back(base + i);
    }
}

} // namespace ppfx::deferred::testscenes
