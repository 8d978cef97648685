// Reads glTF accessors into the plain arrays the Scene keeps: any component type (normalized or not), any
// byte stride, every range checked against its buffer view and buffer before a byte is read, because the
// file, not the code, decides the offsets. Internal to the loader (it exposes tinygltf types).
#pragma once

#include "scene/GltfReport.h"

#include <cstdint>
#include <optional>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace ppfx::deferred {

class GltfAccessorReader {
public:
    GltfAccessorReader(const tinygltf::Model& model, GltfReport& report) : model_(model), report_(report) {}

    // The accessor's elements as floats, `components` per element (the accessor's type must have exactly
    // that many). Normalized integers map to [0,1] / [-1,1] as glTF defines. nullopt after a diagnostic.
    std::optional<std::vector<float>> floats(int accessor, int components, const std::string& jsonPath);
    // Index data: a SCALAR accessor of unsigned byte, short or int.
    std::optional<std::vector<std::uint32_t>> indices(int accessor, const std::string& jsonPath);

private:
    struct Layout {
        const unsigned char* data = nullptr; // null: no buffer view, all elements zero (glTF allows it)
        std::size_t stride = 0;
        std::size_t count = 0;
        int components = 0;
        int componentType = 0;
        bool normalized = false;
    };
    std::optional<Layout> layout(int accessor, const std::string& jsonPath);

    const tinygltf::Model& model_;
    GltfReport& report_;
};

} // namespace ppfx::deferred
